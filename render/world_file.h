#pragma once
// Georeferencing of an orthophoto: the ESRI world file (six lines A, D, B, E, C, F)
// and the linear unit of its coordinate system from a WKT file.
#include <string>

namespace boomerang::render {

// Pixel (col, row), with the centre of the top-left pixel at (0, 0), to map coordinates
// in the coordinate system's unit: X = a col + b row + c, Y = d col + e row + f.
struct WorldFile {
  double a = 1.0;   // X per column (pixel width)
  double d = 0.0;   // Y per column (rotation)
  double b = 0.0;   // X per row (rotation)
  double e = -1.0;  // Y per row (minus the pixel height, north up)
  double c = 0.0;   // X of the top-left pixel's centre
  double f = 0.0;   // Y of the top-left pixel's centre
};

// Parses a world file. Throws InputError(path, line, ...) for a missing file, a line that
// is not a number, fewer than six values, or a singular (zero-area) pixel.
WorldFile ReadWorldFile(const std::string& path);
WorldFile ParseWorldFile(const std::string& text, const std::string& name);

struct LinearUnit {
  std::string name = "metre";
  double metres = 1.0;  // metres per unit
};

// The linear unit of a projected coordinate system in WKT (WKT1 PROJCS[... UNIT[...]] or
// WKT2 PROJCRS[... LENGTHUNIT[...]]); a WKT with no linear unit gives metres. Throws
// InputError for an unreadable file, a syntax error, or a geographic (degree) system.
LinearUnit ReadWktLinearUnit(const std::string& path);
LinearUnit ParseWktLinearUnit(const std::string& text, const std::string& name);

}  // namespace boomerang::render
