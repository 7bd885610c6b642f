#pragma once
// Small mesh files for the mesh tests: an axis-aligned box as a Wavefront OBJ (metres, with a
// material whose texture file is missing), and one triangle as COLLADA in millimetres whose
// up_axis says what it is told (its data is z-up).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

namespace hsm::testing {

inline void WriteText(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

// A box [x0, x1] x [y0, y1] x [z0, z1] of 12 outward triangles; `mtl` names a material file
// (written beside it, naming a missing texture) or "" for none.
inline void WriteBoxObj(const std::string& path, double x0, double y0, double z0, double x1,
                        double y1, double z1, const std::string& mtl = "") {
  std::string s;
  if (!mtl.empty()) {
    s += "mtllib " + mtl + "\nusemtl m\n";
    const std::string dir = path.substr(0, path.find_last_of('/') + 1);
    WriteText(dir + mtl, "newmtl m\nKd 0.2 0.4 0.8\nmap_Kd missing_texture.png\n");
  }
  char line[128];
  for (int i = 0; i < 8; ++i) {
    std::snprintf(line, sizeof line, "v %.6f %.6f %.6f\n", i & 1 ? x1 : x0, i & 2 ? y1 : y0,
                  i & 4 ? z1 : z0);
    s += line;
  }
  // Faces (1-based), counter-clockwise seen from outside.
  s += "f 1 3 2\nf 2 3 4\nf 5 6 7\nf 6 8 7\nf 1 2 5\nf 2 6 5\nf 3 7 4\nf 4 7 8\nf 1 5 3\nf 3 5 7\n"
       "f 2 4 6\nf 4 8 6\n";
  WriteText(path, s);
}

// A closed cylinder of radius r and height h standing on z = 0, n sides.
inline void WriteCylinderObj(const std::string& path, double r, double h, int n = 32) {
  std::string s;
  char line[160];
  for (int i = 0; i < n; ++i) {
    const double a = 2 * 3.14159265358979 * i / n, x = r * std::cos(a), y = r * std::sin(a);
    std::snprintf(line, sizeof line, "v %.6f %.6f 0\nv %.6f %.6f %.6f\n", x, y, x, y, h);
    s += line;
  }
  std::snprintf(line, sizeof line, "v 0 0 0\nv 0 0 %.6f\n", h);
  s += line;
  const int c0 = 2 * n + 1, c1 = 2 * n + 2;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n, a = 2 * i + 1, b = 2 * i + 2, c = 2 * j + 1, d = 2 * j + 2;
    std::snprintf(line, sizeof line, "f %d %d %d\nf %d %d %d\nf %d %d %d\nf %d %d %d\n", a, c, b, b,
                  c, d, c0, c, a, c1, b, d);
    s += line;
  }
  WriteText(path, s);
}

inline void WriteTriangleDae(const std::string& path, const std::string& up = "Y_UP") {
  std::string text = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="millimeter" meter="0.001"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries>
    <geometry id="g"><mesh>
      <source id="p"><float_array id="pa" count="9">0 0 0 100 0 0 0 50 200</float_array>
        <technique_common><accessor source="#pa" count="3" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common></source>
      <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
      <triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#g"/></node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)";
  text.replace(text.find("Y_UP"), 4, up);
  WriteText(path, text);
}

}  // namespace hsm::testing
