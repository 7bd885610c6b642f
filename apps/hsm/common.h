#pragma once
// The command line's shared pieces: subcommand help layout, the common flags, and the command
// registry. A command file only binds flags to its pipeline's options and calls the pipeline
// (lib/hsm/pipeline/); errors become exit codes in main.cc.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "hsm/pipeline/common.h"

namespace hsm::app {

// A subcommand whose listing shows the first line of `help` and whose own --help shows the
// rest (details and examples) after the options.
CLI::App* AddCommand(CLI::App* parent, const std::string& name, const std::string& help);
// The common flags a command takes: --out and --quiet always, the others where they mean
// something for that command (no flag is accepted and then ignored).
// Checks a [NAME=]PATH argument: PATH must be an existing file (a whole argument that names an
// existing file is a PATH, '=' or not).
CLI::Validator NamedExistingFile();
enum CommonFlag : int { kConfigFlag = 1, kSeedFlag = 2, kThreadsFlag = 4 };
void AddCommonFlags(CLI::App* cmd, pipeline::RunOptions* f, const std::string& default_out,
                    int which = kConfigFlag | kSeedFlag | kThreadsFlag);
// Sets `run` (the command's pipeline) as the command's callback, run holding its --out folder
// (FolderLock, core/file.h): a second run into the same folder refuses with a clear message while
// this one writes, and temporaries a killed run left there are removed first.
void RunInOutputFolder(CLI::App* cmd, const pipeline::RunOptions* f, std::function<void()> run);
// --map-format json|binary: the maps' file format (maps.json or maps.hsmb).
void AddMapFormatFlag(CLI::App* cmd, std::string* format);

// The exit status of a command that finished without an error (0 unless it sets another, as
// `eval compare` does for a regression); main() returns it.
int& ExitStatus();

// Each cmd_<name>.cc defines one of these; main.cc calls them all.
void RegisterMapReplay(CLI::App& app);
void RegisterMapQuery(CLI::App& app);
void RegisterMapMerge(CLI::App& app);
void RegisterEval(CLI::App& app);
void RegisterGenerate(CLI::App& app);
void RegisterExtract(CLI::App& app);
void RegisterTrain(CLI::App& app);
void RegisterClassify(CLI::App& app);
void RegisterFitLogistic(CLI::App& app);
void RegisterSimulate(CLI::App& app);
void RegisterPlan(CLI::App& app);
void RegisterRender(CLI::App& app);
// The `extract groups` subcommand (cmd_extract_groups.cc), added by RegisterExtract.
void RegisterExtractGroups(CLI::App* extract);
// The `extract objects` subcommand (cmd_extract_objects.cc), added by RegisterExtract.
void RegisterExtractObjects(CLI::App* extract);
// The `extract rgbd` subcommand (cmd_extract_rgbd.cc), added by RegisterExtract.
void RegisterExtractRgbd(CLI::App* extract);
// The `train hog` subcommand (cmd_train_hog.cc), added by RegisterTrain.
void RegisterTrainHog(CLI::App* train);
void RegisterTrainObjects(CLI::App* train);
// The `eval groups` subcommand (cmd_eval_groups.cc), added by RegisterEval.
void RegisterEvalGroups(CLI::App* eval);
// The `eval posture` subcommand (cmd_eval_posture.cc), added by RegisterEval.
void RegisterEvalPosture(CLI::App* eval);
// The `eval compare` subcommand (cmd_eval_compare.cc), added by RegisterEval.
void RegisterEvalCompare(CLI::App* eval);
void RegisterEvalAnomalies(CLI::App* eval);
void RegisterEvalPresence(CLI::App* eval);

}  // namespace hsm::app
