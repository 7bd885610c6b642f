#pragma once
// Pictures of context maps.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hsm/grid/occupancy_grid.h"
#include "hsm/grid/places.h"
#include "hsm/learn/calibration.h"
#include "hsm/learn/metrics.h"
#include "hsm/learn/multinomial_logistic.h"
#include "hsm/mapping/context_mapper.h"

namespace hsm::viz {

// Colour (RGB) of context i: a fixed palette, cycling beyond its length.
std::array<uint8_t, 3> ContextColour(int i);

// Renders a grid-mode context map at time t on its occupancy grid, as PNG (written atomically):
// occupied cells black, unknown space dark grey; map cells with information get the colour of
// their most likely context, paler the higher their entropy; free cells with no information are
// light grey. A legend names the colours.
void RenderGridMap(const mapping::ContextMapper& mapper, const grid::PlaceSet& places,
                   const grid::OccupancyGrid& occupancy, double t, const std::string& png_path);

// Draws a confusion matrix (rows truth, columns prediction) as a PNG: each cell coloured by its
// row-normalised share (recall for the diagonal), printed as count and percentage; row labels
// with their support, column labels, a title, and a colour bar. Classes that occur in neither
// truth nor prediction are left out. Written atomically; IoError on failure.
// `labels` names the k classes (empty: "0", "1", ...; another size is a ConfigError). Text is
// drawn with OpenCV's ASCII-only Hershey fonts: common non-ASCII sequences of the title and
// labels are substituted ("±" -> "+/-", "—" -> "-", "°" -> "deg", ...), any other
// non-ASCII character becomes "?". A long title is drawn smaller (down to a minimum size) and
// widens the picture beyond that. Layout: cells of one size, coloured from white (share
// 0) to ContextColour(0) (share 1); a row with no support (a class only predicted) is grey.
void RenderConfusionMatrix(const learn::ConfusionMatrix& cm, const std::vector<std::string>& labels,
                           const std::string& title, const std::string& path);

// A reliability diagram (calibration): one bar per confidence bin at the bin's accuracy, shaded
// by its sample count, the bin's mean confidence as a red line, the diagonal of perfect
// calibration, and the ECE / MCE. Written atomically as PNG. With `binary`, the table is of
// binary predictions (learn::BinaryReliability) and the axes say so: predicted probability
// against the observed frequency.
void RenderReliabilityDiagram(const learn::Reliability& r, const std::string& title,
                              const std::string& path, bool binary = false);

// A one-input logistic model's class probabilities against the evidence value over [x0, x1]
// (thesis Fig. 2-2(c)), one coloured curve per class with a legend, and the samples as ticks
// along the bottom (one row per class). ConfigError when classes.size() != model.k() or the
// model's input is not one value.
void RenderEvidenceCurves(const learn::MultinomialLogistic& model,
                          const std::vector<std::string>& classes, double x0, double x1,
                          const std::vector<double>& sample_values,
                          const std::vector<int>& sample_classes, const std::string& title,
                          const std::string& xlabel, const std::string& path);

// One value's distribution in several groups (e.g. data sets): per group its histogram over the
// pooled 1st-99th percentile range (40 bins; values outside go to the end bins), as the share
// of the group's values per bin, drawn as a step line in ContextColour(group) and scaled so the
// tallest bin of any group reaches the top; a legend with each group's name, count, mean and
// standard deviation. Groups without values are listed but not drawn. Written atomically as PNG.
void RenderDistributions(const std::vector<std::vector<double>>& values,
                         const std::vector<std::string>& names, const std::string& title,
                         const std::string& xlabel, const std::string& path);

// ROC curves (false-positive rate against true-positive rate), one per named curve in
// ContextColour(i) with its AUC in the legend, and the diagonal of chance. Written atomically as
// PNG.
void RenderRocCurves(const std::vector<std::vector<std::pair<double, double>>>& curves,
                     const std::vector<std::string>& names, const std::vector<double>& aucs,
                     const std::string& title, const std::string& path);

}  // namespace hsm::viz
