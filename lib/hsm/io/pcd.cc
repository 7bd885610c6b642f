#include "hsm/io/pcd.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

#include "hsm/core/error.h"
#include "hsm/core/file.h"
#include "hsm/io/text_lines.h"

namespace hsm::io {
namespace {

struct Field {
  std::string name;
  int size = 4;       // bytes per value
  char type = 'F';    // F float, U unsigned, I signed
  int count = 1;      // values per point
  size_t offset = 0;  // bytes from the start of a point (binary layout)
};

long HeaderInt(std::string_view s, const char* what, const std::string& at) {
  long v = 0;
  HSM_CHECK(ParseInt(s, &v), DataError, at, ": ", what, " must be an integer, got '", s, "'");
  return v;
}

// One value of field `f` at `p` (its bytes), as a double (integers exactly up to 2^53).
double Value(const Field& f, const char* p) {
  switch (f.type) {
    case 'F':
      if (f.size == 4) {
        float v;
        std::memcpy(&v, p, 4);
        return v;
      } else {
        double v;
        std::memcpy(&v, p, 8);
        return v;
      }
    case 'U': {
      uint64_t v = 0;
      std::memcpy(&v, p, static_cast<size_t>(f.size));  // little-endian, as PCL writes
      return static_cast<double>(v);
    }
    default: {
      int64_t v = 0;
      std::memcpy(&v, p, static_cast<size_t>(f.size));
      const int shift = 64 - 8 * f.size;  // sign-extend
      return static_cast<double>((v << shift) >> shift);
    }
  }
}

// A field value that must be a 32-bit unsigned integer (rgb packed as a number, a label).
// Anything else (not finite, negative beyond int32, beyond uint32) is bad data: casting it
// would be undefined behaviour. A negative value of a signed field keeps its bits, as PCL's
// int32 rgb does.
uint32_t ToUint32(double x, const std::string& name, size_t point, const std::string& field) {
  HSM_CHECK(std::isfinite(x) && x >= -2147483648.0 && x < 4294967296.0, DataError, name, ": point ",
            point, " field ", field, ": ", x, " is not a 32-bit integer");
  return x < 0 ? static_cast<uint32_t>(static_cast<int32_t>(x)) : static_cast<uint32_t>(x);
}

uint32_t Bits32(const char* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

}  // namespace

bool PointCloud::Valid(size_t i) const {
  return std::isfinite(xyz[3 * i]) && std::isfinite(xyz[3 * i + 1]) &&
         std::isfinite(xyz[3 * i + 2]);
}

std::string LzfDecompress(const std::string& in, size_t raw_size, const std::string& name) {
  std::string out(raw_size, '\0');
  const auto* ip = reinterpret_cast<const uint8_t*>(in.data());
  const uint8_t* const in_end = ip + in.size();
  size_t op = 0;
  while (ip < in_end) {
    unsigned ctrl = *ip++;
    if (ctrl < 32) {  // a literal run of ctrl + 1 bytes
      const size_t len = ctrl + 1;
      HSM_CHECK(op + len <= raw_size && ip + len <= in_end, DataError, name,
                ": compressed data overruns its stated size");
      std::memcpy(out.data() + op, ip, len);
      op += len, ip += len;
      continue;
    }
    // A back reference: length (ctrl >> 5) + 2, distance ((ctrl & 31) << 8) + next byte + 1.
    size_t len = ctrl >> 5;
    if (len == 7) {
      HSM_CHECK(ip < in_end, DataError, name, ": compressed data ends inside a back reference");
      len += *ip++;
    }
    HSM_CHECK(ip < in_end, DataError, name, ": compressed data ends inside a back reference");
    const size_t dist = ((ctrl & 31u) << 8) + *ip++ + 1;
    len += 2;
    HSM_CHECK(dist <= op && op + len <= raw_size, DataError, name,
              ": compressed data refers outside its output");
    for (size_t k = 0; k < len; ++k, ++op) out[op] = out[op - dist];  // may overlap
  }
  HSM_CHECK(op == raw_size, DataError, name, ": compressed data holds ", op,
            " bytes, the header says ", raw_size);
  return out;
}

PointCloud ReadPcd(const std::string& path) { return ParsePcd(ReadTextFile(path), path); }

PointCloud ParsePcd(const std::string& bytes, const std::string& name) {
  std::vector<Field> fields;
  long width = -1, height = -1, points = -1;
  std::string data;
  size_t pos = 0;
  int line_no = 0;
  std::vector<int> sizes, counts;
  std::vector<char> types;
  std::vector<std::string_view> t;  // a line's tokens
  while (data.empty()) {
    HSM_CHECK(pos < bytes.size(), DataError, name, ": the header ends before its DATA line");
    size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) end = bytes.size();
    SplitTokens(std::string_view(bytes).substr(pos, end - pos), &t);
    pos = end + 1;
    ++line_no;
    if (t.empty() || t[0][0] == '#') continue;
    const std::string_view key = t[0];
    const std::string at = internal::Concat(name, ":", line_no);
    if (key == "VERSION" || key == "VIEWPOINT") continue;
    HSM_CHECK(t.size() >= 2, DataError, at, ": ", key, " without a value");
    if (key == "FIELDS") {
      for (size_t k = 1; k < t.size(); ++k) fields.push_back({std::string(t[k])});
    } else if (key == "SIZE") {
      for (size_t k = 1; k < t.size(); ++k)
        sizes.push_back(static_cast<int>(HeaderInt(t[k], "SIZE", at)));
    } else if (key == "TYPE") {
      for (size_t k = 1; k < t.size(); ++k) {
        HSM_CHECK(t[k] == "F" || t[k] == "U" || t[k] == "I", DataError, at,
                  ": TYPE must be F, U or I, got '", t[k], "'");
        types.push_back(t[k][0]);
      }
    } else if (key == "COUNT") {
      for (size_t k = 1; k < t.size(); ++k)
        counts.push_back(static_cast<int>(HeaderInt(t[k], "COUNT", at)));
    } else if (key == "WIDTH") {
      width = HeaderInt(t[1], "WIDTH", at);
    } else if (key == "HEIGHT") {
      height = HeaderInt(t[1], "HEIGHT", at);
    } else if (key == "POINTS") {
      points = HeaderInt(t[1], "POINTS", at);
    } else if (key == "DATA") {
      data = std::string(t[1]);
      HSM_CHECK(data == "ascii" || data == "binary" || data == "binary_compressed", DataError, at,
                ": DATA must be ascii, binary or binary_compressed, got '", data, "'");
    } else {
      throw DataError(internal::Concat(at, ": unknown header line '", key, "'"));
    }
  }
  HSM_CHECK(!fields.empty(), DataError, name, ": no FIELDS line");
  HSM_CHECK(sizes.size() == fields.size() && types.size() == fields.size(), DataError, name,
            ": FIELDS, SIZE and TYPE must list the same number of fields (", fields.size(), ", ",
            sizes.size(), ", ", types.size(), ")");
  HSM_CHECK(counts.empty() || counts.size() == fields.size(), DataError, name,
            ": COUNT must list one count per field");
  HSM_CHECK(width >= 0 && height >= 1, DataError, name, ": WIDTH and HEIGHT must be given (", width,
            " x ", height, ")");
  if (points < 0) points = width * height;
  HSM_CHECK(points == width * height, DataError, name, ": POINTS ", points,
            " is not WIDTH x HEIGHT (", width, " x ", height, ")");
  size_t point_bytes = 0;
  int ix = -1, iy = -1, iz = -1, irgb = -1, ilabel = -1;
  for (size_t k = 0; k < fields.size(); ++k) {
    Field& f = fields[k];
    f.size = sizes[k];
    f.type = types[k];
    f.count = counts.empty() ? 1 : counts[k];
    const bool ok = f.type == 'F' ? (f.size == 4 || f.size == 8)
                                  : (f.size == 1 || f.size == 2 || f.size == 4 || f.size == 8);
    HSM_CHECK(ok && f.count >= 1, DataError, name, ": field '", f.name, "' has SIZE ", f.size,
              " TYPE ", f.type, " COUNT ", f.count);
    f.offset = point_bytes;
    point_bytes += static_cast<size_t>(f.size) * f.count;
    const int i = static_cast<int>(k);
    if (f.name == "x") ix = i;
    if (f.name == "y") iy = i;
    if (f.name == "z") iz = i;
    if ((f.name == "rgb" || f.name == "rgba") && f.size == 4) irgb = i;
    if (f.name == "label" && f.type != 'F') ilabel = i;
  }
  HSM_CHECK(ix >= 0 && iy >= 0 && iz >= 0, DataError, name, ": no x, y and z fields");
  const size_t n = static_cast<size_t>(points);
  // The header's size against the file's before anything is allocated: binary data holds
  // point_bytes per point, an ascii point takes at least two characters ("0\n" a value), and LZF
  // expands at most 264 bytes from 2 (a back reference), 132 times its size.
  const size_t rest = bytes.size() - std::min(pos, bytes.size());
  if (data == "binary")
    HSM_CHECK(rest >= n * point_bytes, DataError, name, ": the binary data holds ",
              rest / std::max<size_t>(1, point_bytes), " points, the header says ", n);
  const double most =
      data == "ascii" ? rest / 2.0 : 132.0 * static_cast<double>(rest) / point_bytes;
  HSM_CHECK((data == "binary" || static_cast<double>(n) <= most) &&
                width <= std::numeric_limits<int>::max() &&
                height <= std::numeric_limits<int>::max(),
            DataError, name, ": the header says ", n, " points (", width, " x ", height,
            "), more than its ", rest, " bytes of ", data, " data can hold");
  PointCloud c;
  c.width = static_cast<int>(width);
  c.height = static_cast<int>(height);
  c.xyz.resize(3 * n);
  if (irgb >= 0) c.rgb.resize(n);
  if (ilabel >= 0) c.label.resize(n);

  if (data == "ascii") {
    size_t values_per_point = 0;
    for (const Field& f : fields) values_per_point += static_cast<size_t>(f.count);
    size_t p = pos;
    for (size_t i = 0; i < n; ++i) {
      size_t end = bytes.find('\n', p);
      if (end == std::string::npos) end = bytes.size();
      HSM_CHECK(p < bytes.size(), DataError, name, ": ", i, " points of ", n,
                " (the data ends early)");
      SplitTokens(std::string_view(bytes).substr(p, end - p), &t);
      p = end + 1;
      if (t.empty()) {
        --i;  // blank line
        continue;
      }
      HSM_CHECK(t.size() == values_per_point, DataError, name, ": point ", i, " has ", t.size(),
                " values, the fields need ", values_per_point);
      size_t k = 0;
      for (size_t fi = 0; fi < fields.size(); ++fi) {
        const Field& f = fields[fi];
        for (int c0 = 0; c0 < f.count; ++c0, ++k) {
          double x;
          HSM_CHECK(ParseDouble(t[k], &x), DataError, name, ": point ", i, " field ", f.name, ": '",
                    t[k], "' is not a number");
          if (c0 != 0) continue;
          const int fi_i = static_cast<int>(fi);
          if (fi_i == ix) c.xyz[3 * i] = static_cast<float>(x);
          if (fi_i == iy) c.xyz[3 * i + 1] = static_cast<float>(x);
          if (fi_i == iz) c.xyz[3 * i + 2] = static_cast<float>(x);
          if (fi_i == irgb) {
            if (f.type == 'F') {
              const float fv = static_cast<float>(x);
              uint32_t b;
              std::memcpy(&b, &fv, 4);
              c.rgb[i] = b & 0xffffffu;
            } else {
              c.rgb[i] = ToUint32(x, name, i, f.name) & 0xffffffu;
            }
          }
          if (fi_i == ilabel) c.label[i] = ToUint32(x, name, i, f.name);
        }
      }
    }
    return c;
  }

  // Binary data: the points one after another (binary) or the fields one after another
  // (binary_compressed, after decompression).
  std::string raw;
  const char* base = nullptr;
  bool by_field = false;
  if (data == "binary") {
    base = bytes.data() + pos;
  } else {
    HSM_CHECK(bytes.size() >= pos + 8, DataError, name, ": no compressed data sizes");
    const uint32_t packed = Bits32(bytes.data() + pos), unpacked = Bits32(bytes.data() + pos + 4);
    HSM_CHECK(unpacked == n * point_bytes, DataError, name, ": the compressed data unpacks to ",
              unpacked, " bytes, ", n, " points need ", n * point_bytes);
    HSM_CHECK(bytes.size() >= pos + 8 + packed, DataError, name, ": the compressed data holds ",
              bytes.size() - pos - 8, " bytes, the header says ", packed);
    raw = LzfDecompress(bytes.substr(pos + 8, packed), unpacked, name);
    base = raw.data();
    by_field = true;
  }
  auto at = [&](int f, size_t i) {
    const Field& fd = fields[f];
    return by_field ? base + fd.offset * n + i * static_cast<size_t>(fd.size) * fd.count
                    : base + i * point_bytes + fd.offset;
  };
  for (size_t i = 0; i < n; ++i) {
    c.xyz[3 * i] = static_cast<float>(Value(fields[ix], at(ix, i)));
    c.xyz[3 * i + 1] = static_cast<float>(Value(fields[iy], at(iy, i)));
    c.xyz[3 * i + 2] = static_cast<float>(Value(fields[iz], at(iz, i)));
    if (irgb >= 0) c.rgb[i] = Bits32(at(irgb, i)) & 0xffffffu;
    if (ilabel >= 0)
      c.label[i] = ToUint32(Value(fields[ilabel], at(ilabel, i)), name, i, fields[ilabel].name);
  }
  return c;
}

void WritePcd(const std::string& path, const PointCloud& c) {
  const size_t n = c.size();
  HSM_CHECK(c.xyz.size() == 3 * n && static_cast<size_t>(c.width) * c.height == n, DataError, path,
            ": the cloud's size is not width x height");
  HSM_CHECK(c.rgb.empty() || c.rgb.size() == n, DataError, path, ": rgb has another size");
  HSM_CHECK(c.label.empty() || c.label.size() == n, DataError, path, ": label has another size");
  std::string fields = "x y z", size = "4 4 4", type = "F F F", count = "1 1 1";
  if (!c.rgb.empty()) fields += " rgba", size += " 4", type += " U", count += " 1";
  if (!c.label.empty()) fields += " label", size += " 4", type += " U", count += " 1";
  std::string out = internal::Concat(
      "# .PCD v0.7 - Point Cloud Data file format (hsm)\nVERSION 0.7\nFIELDS ", fields, "\nSIZE ",
      size, "\nTYPE ", type, "\nCOUNT ", count, "\nWIDTH ", c.width, "\nHEIGHT ", c.height,
      "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS ", n, "\nDATA binary\n");
  const size_t stride = 12 + (c.rgb.empty() ? 0 : 4) + (c.label.empty() ? 0 : 4);
  const size_t head = out.size();
  out.resize(head + stride * n);
  char* p = out.data() + head;
  for (size_t i = 0; i < n; ++i) {
    std::memcpy(p, &c.xyz[3 * i], 12);
    p += 12;
    if (!c.rgb.empty()) {
      const uint32_t rgba = 0xff000000u | (c.rgb[i] & 0xffffffu);  // opaque, as PCL expects
      std::memcpy(p, &rgba, 4);
      p += 4;
    }
    if (!c.label.empty()) {
      std::memcpy(p, &c.label[i], 4);
      p += 4;
    }
  }
  AtomicWriteFile(path, out);
}

PointCloud Regrid(const PointCloud& c, const Intrinsics& k, const std::string& name,
                  long* dropped) {
  HSM_CHECK(k.fx > 0 && k.fy > 0 && k.width > 0 && k.height > 0 && k.width <= kMaxGridSide &&
                k.height <= kMaxGridSide && std::isfinite(k.cx) && std::isfinite(k.cy),
            DataError, name, ": re-gridding needs positive focal lengths and an image of 1 to ",
            kMaxGridSide, " pixels a side");
  PointCloud out;
  out.width = k.width;
  out.height = k.height;
  const size_t n = static_cast<size_t>(k.width) * k.height;
  out.xyz.assign(3 * n, std::numeric_limits<float>::quiet_NaN());
  if (!c.rgb.empty()) out.rgb.assign(n, 0);
  if (!c.label.empty()) out.label.assign(n, 0);
  long lost = 0, kept = 0;
  for (size_t i = 0; i < c.size(); ++i) {
    if (!c.Valid(i) || !(c.xyz[3 * i + 2] > 0)) {
      lost += c.Valid(i);
      continue;
    }
    const double z = c.xyz[3 * i + 2];
    const long u = std::lround(k.fx * c.xyz[3 * i] / z + k.cx);
    const long v = std::lround(k.fy * c.xyz[3 * i + 1] / z + k.cy);
    if (u < 0 || v < 0 || u >= k.width || v >= k.height) {
      ++lost;
      continue;
    }
    const size_t j = static_cast<size_t>(v) * k.width + static_cast<size_t>(u);
    const bool empty = !std::isfinite(out.xyz[3 * j + 2]);
    if (!empty) ++lost;
    if (!empty && out.xyz[3 * j + 2] <= z) continue;
    kept += empty;
    std::copy(&c.xyz[3 * i], &c.xyz[3 * i] + 3, &out.xyz[3 * j]);
    if (!c.rgb.empty()) out.rgb[j] = c.rgb[i];
    if (!c.label.empty()) out.label[j] = c.label[i];
  }
  HSM_CHECK(kept > 0, DataError, name, ": no point lands in the ", k.width, " x ", k.height,
            " image of the given intrinsics");
  if (dropped) *dropped = lost;
  return out;
}

namespace {

// The lattice spacing of values that sit on a grid of step s (plus the rounding of the file's
// numbers): sorted values within 1e-4 of each other are one lattice line (a pixel column or row:
// 0.05 px at f = 525, so any camera below 2,500 px), and the step is the median of the gaps
// between neighbouring lines that are no more than 1.5 times the small gaps (neighbouring
// columns; larger gaps skip empty ones).
std::optional<double> LatticeStep(std::vector<double> a) {
  std::sort(a.begin(), a.end());
  std::vector<double> lines;
  double sum = 0;
  long count = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    if (i > 0 && a[i] - a[i - 1] > 1e-4) {
      lines.push_back(sum / static_cast<double>(count));
      sum = 0, count = 0;
    }
    sum += a[i];
    ++count;
  }
  lines.push_back(sum / static_cast<double>(count));
  std::vector<double> gaps;
  for (size_t i = 1; i < lines.size(); ++i) gaps.push_back(lines[i] - lines[i - 1]);
  if (gaps.size() < 3) return std::nullopt;
  std::sort(gaps.begin(), gaps.end());
  const double g0 = gaps[gaps.size() / 20];
  std::vector<double> near;
  for (double g : gaps) {
    if (g < 1.5 * g0) near.push_back(g);
  }
  return near[near.size() / 2];
}

// The offset c in [0, 1) with f a + c nearest integers (circular mean), and the RMS distance.
std::pair<double, double> LatticeOffset(const std::vector<double>& a, double f) {
  double sc = 0, ss = 0;
  for (double x : a) {
    const double ph = 2 * M_PI * (f * x);
    sc += std::cos(ph), ss += std::sin(ph);
  }
  double c = -std::atan2(ss, sc) / (2 * M_PI);
  c -= std::floor(c);
  double e2 = 0;
  for (double x : a) {
    const double r = f * x + c;
    e2 += (r - std::round(r)) * (r - std::round(r));
  }
  return {c, std::sqrt(e2 / static_cast<double>(a.size()))};
}

}  // namespace

std::optional<Intrinsics> FitLattice(const PointCloud& c) {
  std::vector<double> ax, ay;
  for (size_t i = 0; i < c.size(); ++i) {
    if (!c.Valid(i) || !(c.xyz[3 * i + 2] > 0)) continue;
    ax.push_back(c.xyz[3 * i] / static_cast<double>(c.xyz[3 * i + 2]));
    ay.push_back(c.xyz[3 * i + 1] / static_cast<double>(c.xyz[3 * i + 2]));
  }
  if (ax.size() < 10) return std::nullopt;
  const auto sx = LatticeStep(ax), sy = LatticeStep(ay);
  if (!sx || !sy) return std::nullopt;
  Intrinsics k;
  k.fx = 1 / *sx;
  k.fy = 1 / *sy;
  const auto [ox, ex] = LatticeOffset(ax, k.fx);
  const auto [oy, ey] = LatticeOffset(ay, k.fy);
  if (ex > 0.05 || ey > 0.05) return std::nullopt;
  // The image: the pixel box of the points on the lattice (within 0.1 px); a stray point off it
  // neither counts nor stretches the image. Nearly every point must be on it.
  double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
  size_t on = 0;
  for (size_t i = 0; i < ax.size(); ++i) {
    const double u = k.fx * ax[i] + ox, v = k.fy * ay[i] + oy;
    if (std::abs(u - std::round(u)) > 0.1 || std::abs(v - std::round(v)) > 0.1) continue;
    ++on;
    u0 = std::min(u0, std::round(u)), u1 = std::max(u1, std::round(u));
    v0 = std::min(v0, std::round(v)), v1 = std::max(v1, std::round(v));
  }
  if (on < 0.99 * static_cast<double>(ax.size())) return std::nullopt;
  if (u1 - u0 + 1 > kMaxGridSide || v1 - v0 + 1 > kMaxGridSide) return std::nullopt;
  k.cx = ox - u0;
  k.cy = oy - v0;
  k.width = static_cast<int>(u1 - u0) + 1;
  k.height = static_cast<int>(v1 - v0) + 1;
  return k;
}

}  // namespace hsm::io
