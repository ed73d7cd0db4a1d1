#include "render/world_file.h"

#include <catch2/catch.hpp>
#include <filesystem>

#include "render/input_error.h"
#include "tests/support/skip.h"

using namespace boomerang::render;

namespace {
std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("A world file gives the six affine terms in A, D, B, E, C, F order", "[render][world_file]") {
  const WorldFile w = ParseWorldFile("0.5\n0.01\n-0.02\n-0.5\n1000.25\n2000.75\n", "t.wld");
  CHECK(w.a == 0.5);
  CHECK(w.d == 0.01);
  CHECK(w.b == -0.02);
  CHECK(w.e == -0.5);
  CHECK(w.c == 1000.25);
  CHECK(w.f == 2000.75);
  // Blank lines and CRLF are tolerated.
  CHECK(ParseWorldFile("1\r\n0\r\n\r\n0\r\n-1\r\n5\r\n6\r\n", "t.wld").f == 6.0);
}

TEST_CASE("World file errors name the file and line", "[render][world_file]") {
  CHECK(ErrorOf([] { ParseWorldFile("1\n0\nzero\n-1\n5\n6\n", "bad.wld"); }) ==
        "bad.wld:3: world file: expected a number, got 'zero'");
  CHECK(ErrorOf([] {
          ParseWorldFile("1\n0\n0\n-1\n", "short.wld");
        }).find("short.wld:4: world file: expected 6 numbers") == 0);
  CHECK(ErrorOf([] { ParseWorldFile("0\n0\n0\n0\n5\n6\n", "flat.wld"); }).find("zero area") != std::string::npos);
  CHECK(ErrorOf([] { ReadWorldFile("/nonexistent/x.wld"); }) == "/nonexistent/x.wld: cannot open world file");
}

TEST_CASE("The WKT's projected unit is found, not the geographic one", "[render][world_file]") {
  const std::string wkt =
      "PROJCS[\"x\",GEOGCS[\"g\",DATUM[\"d\",SPHEROID[\"s\",6378137,298.25]],PRIMEM[\"Greenwich\",0],"
      "UNIT[\"degree\",0.0174532925199433]],PROJECTION[\"Lambert\"],PARAMETER[\"false_easting\",1e6],"
      "UNIT[\"foot\",0.3048,AUTHORITY[\"EPSG\",\"9002\"]]]";
  const LinearUnit u = ParseWktLinearUnit(wkt, "x.wkt");
  CHECK(u.name == "foot");
  CHECK(u.metres == 0.3048);
  // WKT2 with the unit inside the axis.
  const LinearUnit u2 = ParseWktLinearUnit(
      "PROJCRS[\"y\",BASEGEOGCRS[\"g\",ANGLEUNIT[\"degree\",0.01745]],CONVERSION[\"c\",METHOD[\"m\"]],"
      "CS[Cartesian,2],AXIS[\"easting\",east,LENGTHUNIT[\"US survey foot\",0.304800609601219]]]",
      "y.wkt");
  CHECK(u2.metres == Approx(0.304800609601219));
  // No unit at all: metres.
  CHECK(ParseWktLinearUnit("LOCAL_CS[\"l\"]", "l.wkt").metres == 1.0);
}

TEST_CASE("Bad WKT is an input error", "[render][world_file]") {
  CHECK(ErrorOf([] {
          ParseWktLinearUnit("PROJCS[\"x\",\nUNIT[\"foot\",0.3048]", "open.wkt");
        }).find("open.wkt:2: WKT syntax error") == 0);
  CHECK(ErrorOf([] {
          ParseWktLinearUnit("GEOGCS[\"wgs\",UNIT[\"degree\",0.0174]]", "geo.wkt");
        }).find("not supported") != std::string::npos);
  CHECK(ErrorOf([] { ParseWktLinearUnit("PROJCS[\"x\",UNIT[\"foot\",big]]", "f.wkt"); }).find("bad factor 'big'") !=
        std::string::npos);
}

TEST_CASE("The Autzen data pack is in feet", "[render][world_file][autzen]") {
  const std::string autzen_dir = boomerang::testing::AutzenDataDir();
  if (autzen_dir.empty()) BOOMERANG_SKIP("the Autzen data pack is not on the data search path");
  const WorldFile w = ReadWorldFile(autzen_dir + "/autzen.wld");
  CHECK(w.a == 1.0);
  CHECK(w.e == -1.0);
  const LinearUnit u = ReadWktLinearUnit(autzen_dir + "/autzen-srs.wkt");
  CHECK(u.name == "foot");
  CHECK(u.metres == 0.3048);
}
