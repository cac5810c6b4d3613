#include <DeformableSurface/image_field_3.h>

#include "test_helpers.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Cartesian = CGAL::Simple_cartesian<double>;

namespace {

// values of f at the voxel positions of a grid
template <class K, class F>
DS::Image_field_3<K> make_image(const std::array<std::size_t, 3>& dims, const std::array<double, 3>& spacing,
                                const typename K::Point_3& origin, const F& f)
{
  std::vector<double> v;
  for(std::size_t k = 0; k < dims[2]; ++k)
    for(std::size_t j = 0; j < dims[1]; ++j)
      for(std::size_t i = 0; i < dims[0]; ++i)
        v.push_back(f(CGAL::to_double(origin.x()) + i * spacing[0], CGAL::to_double(origin.y()) + j * spacing[1],
                      CGAL::to_double(origin.z()) + k * spacing[2]));
  return DS::Image_field_3<K>(dims, spacing, origin, v);
}

} // namespace

TEMPLATE_TEST_CASE("trilinear value and gradient reproduce a linear function in world units", "[image_field_3]",
                   Epick, Cartesian)
{
  using K = TestType;
  using P = typename K::Point_3;
  const P origin(-1, 2, 0.5);
  const auto lin = [](double x, double y, double z) { return 3 * x - 2 * y + 0.5 * z + 1; };
  const auto img = make_image<K>({7, 5, 9}, {0.5, 0.25, 2.0}, origin, lin);
  CHECK(img.voxel(2, 3, 4) == Approx(lin(-1 + 1.0, 2 + 0.75, 0.5 + 8)));
  CHECK(img.voxel_position(2, 3, 4) == P(0, 2.75, 8.5));
  CHECK(img.bbox() == CGAL::Bbox_3(-1, 2, 0.5, 2, 3, 16.5));
  for(double x : {-1.0, -0.3, 0.7, 2.0})
    for(double y : {2.0, 2.3, 3.0})
      for(double z : {0.5, 3.3, 16.5}) {
        const P p(x, y, z);
        REQUIRE(img.contains(p));
        CHECK(CGAL::to_double(img.value(p)) == Approx(lin(x, y, z)).margin(1e-12));
        const auto g = img.gradient(p);
        CHECK(CGAL::to_double(g.x()) == Approx(3).margin(1e-12));
        CHECK(CGAL::to_double(g.y()) == Approx(-2).margin(1e-12));
        CHECK(CGAL::to_double(g.z()) == Approx(0.5).margin(1e-12));
      }
}

TEST_CASE("the iso-surface distance is exact on a linear image and infinite where the image is flat", "[image_field_3]")
{
  using P = Epick::Point_3;
  // |grad I| = 5: the distance to the plane 3x + 4y = iso, positive on the darker side
  const auto lin = [](double x, double y, double) { return 3 * x + 4 * y; };
  const auto img = make_image<Epick>({6, 6, 3}, {0.5, 0.5, 1}, P(0, 0, 0), lin);
  for(const P& p : {P(0.3, 0.7, 1), P(2.1, 0.2, 0.5), P(1.0, 1.0, 2)}) {
    const double plane = (lin(p.x(), p.y(), 0) - 7) / 5;
    CHECK(CGAL::to_double(img.iso_surface_distance(p, 7)) == Approx(-plane).margin(1e-12));
  }
  const auto flat = make_image<Epick>({3, 3, 3}, {1, 1, 1}, P(0, 0, 0), [](double, double, double) { return 2.0; });
  CHECK(flat.iso_surface_distance(P(1, 1, 1), 3) == std::numeric_limits<double>::infinity());
  CHECK(flat.iso_surface_distance(P(1, 1, 1), 1) == -std::numeric_limits<double>::infinity());
  CHECK(flat.iso_surface_distance(P(1, 1, 1), 2) == 0);
}

TEST_CASE("outside the image the field is extended by its border value", "[image_field_3]")
{
  using P = Epick::Point_3;
  const auto lin = [](double x, double y, double z) { return x + 10 * y + 100 * z; };
  const auto img = make_image<Epick>({4, 4, 4}, {1, 1, 1}, P(0, 0, 0), lin);
  const P outside(5, 1.5, -2); // beyond x = 3 and below z = 0
  CHECK(!img.contains(outside));
  CHECK(img.value(outside) == Approx(lin(3, 1.5, 0)));
  const auto g = img.gradient(outside);
  CHECK(g.x() == 0);
  CHECK(g.y() == Approx(10));
  CHECK(g.z() == 0);
  // continuity across the border
  CHECK(img.value(P(3 + 1e-9, 1, 1)) == Approx(img.value(P(3, 1, 1))));
  // far away and NaN queries stay finite
  CHECK(std::isfinite(img.value(P(1e300, -1e300, 0))));
  CHECK(std::isfinite(img.value(P(std::numeric_limits<double>::quiet_NaN(), 0, 0))));
}

TEST_CASE("Gaussian smoothing keeps constants and blurs by sigma in world units", "[image_field_3]")
{
  using P = Epick::Point_3;
  const auto constant = make_image<Epick>({9, 9, 9}, {0.5, 0.5, 0.5}, P(0, 0, 0), [](double, double, double) { return 4.0; });
  const auto sc = constant.gaussian_smoothed(1.0);
  for(double v : sc.voxels())
    CHECK(v == Approx(4.0));
  // a unit impulse: the blurred profile along x has standard deviation sigma (in world units)
  const double h = 0.25, sigma = 1.0;
  std::vector<double> v(41 * 1 * 1, 0.0);
  v[20] = 1;
  DS::Image_field_3<Epick> impulse({41, 1, 1}, {h, h, h}, P(0, 0, 0), v);
  const auto blurred = impulse.gaussian_smoothed(sigma);
  double mass = 0, var = 0;
  for(std::size_t i = 0; i < 41; ++i) {
    const double x = (double(i) - 20) * h;
    mass += blurred.voxel(i, 0, 0);
    var += blurred.voxel(i, 0, 0) * x * x;
  }
  CHECK(mass == Approx(1.0));
  CHECK(std::sqrt(var / mass) == Approx(sigma).epsilon(0.02));
  CHECK(impulse.gaussian_smoothed(0).voxels() == impulse.voxels());
}

TEST_CASE("edge-stopping g of a blurred step is near 1 on flat regions and minimal on the edge", "[image_field_3]")
{
  using P = Epick::Point_3;
  // a step of height 100 at x = 8 (world units), voxel size 0.5
  const auto step = make_image<Epick>({33, 6, 6}, {0.5, 0.5, 0.5}, P(0, 0, 0),
                                      [](double x, double, double) { return x < 8 ? 0.0 : 100.0; });
  const auto g = step.edge_stopping(1.0, 1.0);
  double gmin = 2, xmin = -1;
  for(std::size_t i = 0; i < 33; ++i) {
    const double gi = g.voxel(i, 3, 3);
    CHECK(gi > 0);
    CHECK(gi <= 1);
    if(gi < gmin) {
      gmin = gi;
      xmin = 0.5 * double(i);
    }
  }
  CHECK(std::abs(xmin - 8) <= 0.5); // the minimum sits on the edge
  CHECK(gmin < 0.01);
  CHECK(g.value(P(1, 1.5, 1.5)) > 0.99);  // flat, far from the edge
  CHECK(g.value(P(15, 1.5, 1.5)) > 0.99);
  // its gradient points away from the edge
  CHECK(g.gradient(P(6.5, 1.5, 1.5)).x() < 0);
  CHECK(g.gradient(P(9.5, 1.5, 1.5)).x() > 0);
  // the potential is lowest on the edge
  const auto pot = step.potential(1.0, 2.0);
  CHECK(pot.value(P(7.75, 1.5, 1.5)) < pot.value(P(3, 1.5, 1.5)));
  CHECK(pot.value(P(3, 1.5, 1.5)) == Approx(0).margin(1e-6));
  // contrast lambda: a larger lambda stops less
  CHECK(step.edge_stopping(1.0, 100.0).value(P(8, 1.5, 1.5)) > g.value(P(8, 1.5, 1.5)));
}

TEST_CASE("sampling a field at the voxel positions", "[image_field_3]")
{
  using P = Epick::Point_3;
  struct Sphere
  {
    double value(const P& p) const { return std::sqrt(CGAL::to_double((p - CGAL::ORIGIN).squared_length())) - 1; }
  };
  const auto img = DS::Image_field_3<Epick>::sample(Sphere(), {21, 21, 21}, {0.1, 0.1, 0.1}, P(-1, -1, -1));
  CHECK(img.voxel(10, 10, 10) == Approx(-1));
  CHECK(img.value(P(0.5, 0, 0)) == Approx(-0.5).margin(1e-12));
}

TEST_CASE("CGAL's liver.inr.gz reads with its voxel size", "[image_field_3][data]")
{
  const auto img = DS::Image_field_3<Epick>::read(ds_test::data_path("images/liver.inr.gz"));
  const auto& d = img.dimensions();
  CHECK(d[0] * d[1] * d[2] > 100000);
  CHECK(img.spacing()[0] > 0);
  double vmax = 0;
  for(double v : img.voxels())
    vmax = std::max(vmax, v);
  CHECK(vmax > 0);
  CGAL::Image_3 raw;
  REQUIRE(raw.read(ds_test::data_path("images/liver.inr.gz")));
  CHECK(img.voxel(d[0] / 2, d[1] / 2, d[2] / 2) == Approx(raw.value(d[0] / 2, d[1] / 2, d[2] / 2)));
  const auto pos = img.voxel_position(d[0] / 2, d[1] / 2, d[2] / 2);
  CHECK(img.value(pos) == Approx(raw.value(d[0] / 2, d[1] / 2, d[2] / 2)));
}

TEST_CASE("bad images are rejected with a clear error", "[image_field_3]")
{
  using P = Epick::Point_3;
  using Img = DS::Image_field_3<Epick>;
  CHECK_THROWS_WITH(Img({0, 3, 3}, {1, 1, 1}, P(0, 0, 0), {}), Catch::Contains("empty"));
  CHECK_THROWS_WITH(Img({2, 2, 2}, {1, 0, 1}, P(0, 0, 0), std::vector<double>(8, 0.0)), Catch::Contains("spacing"));
  CHECK_THROWS_WITH(Img({2, 2, 2}, {1, 1, 1}, P(0, 0, 0), std::vector<double>(7, 0.0)), Catch::Contains("expected 8"));
  std::vector<double> nan(8, 0.0);
  nan[5] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(Img({2, 2, 2}, {1, 1, 1}, P(0, 0, 0), nan), Catch::Contains("value 5"));
  CHECK_THROWS_AS(Img::read("/nonexistent/image.inr"), std::runtime_error);
  CHECK_THROWS_WITH(Img::read("/nonexistent/image.inr"), Catch::Contains("/nonexistent/image.inr"));
  const Img ok({2, 2, 2}, {1, 1, 1}, P(0, 0, 0), std::vector<double>(8, 1.0));
  CHECK_THROWS_WITH(ok.gaussian_smoothed(-1), Catch::Contains("sigma"));
  CHECK_THROWS_WITH(ok.edge_stopping(1, 0), Catch::Contains("lambda"));
  CHECK_THROWS_AS(Img(CGAL::Image_3()), std::invalid_argument);
}

TEST_CASE("Image_field_3::read checks the INRIMAGE-4 header before CGAL reads the file", "[image_field_3]")
{
  using Img = DS::Image_field_3<Epick>;
  auto write = [](const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  };
  auto inr = [](const std::string& fields, std::size_t voxel_bytes) {
    std::string h = "#INRIMAGE-4#{\n" + fields + (fields.find("CPU=") == std::string::npos ? "CPU=decm\n" : "");
    h += std::string(256 - 4 - h.size(), '\n') + "##}\n";
    return h + std::string(voxel_bytes, '\x01');
  };
  // a well-formed 2 x 3 x 4 image of bytes, and one of floats with its voxel sizes
  const Img a = Img::read(write("read_ok.inr", inr("XDIM=2\nYDIM=3\nZDIM=4\nTYPE=unsigned fixed\nPIXSIZE=8 bits\n", 24)));
  CHECK(a.dimensions() == std::array<std::size_t, 3>{2, 3, 4});
  CHECK(a.voxel(1, 2, 3) == 1);
  // CGAL's data has a header shorter than 256 bytes
  CHECK(Img::read(ds_test::data_path("images/small-scalar.inr")).dimensions()[0] == 2);
  // what CGAL's reader would allocate, loop on, or take for another format
  CHECK_THROWS_WITH(Img::read(write("read_pgm.inr", "P2\n2 2\n255\n1 2 3 4\n")), Catch::Contains("not an INRIMAGE-4 file"));
  CHECK_THROWS_WITH(Img::read(write("read_short.inr", "#INRIM")), Catch::Contains("too short"));
  CHECK_THROWS_WITH(Img::read(write("read_open.inr", "#INRIMAGE-4#{\nXDIM=2\n")), Catch::Contains("does not end"));
  CHECK_THROWS_WITH(Img::read(write("read_huge.inr", inr("XDIM=100000\nYDIM=100000\nZDIM=100000\n", 8))),
                    Catch::Contains("more than 10^12 bytes"));
  CHECK_THROWS_WITH(Img::read(write("read_big.inr", inr("XDIM=1000\nYDIM=1000\nZDIM=100\n", 8))),
                    Catch::Contains("holds 8 bytes of voxels, its header announces 100000000"));
  CHECK_THROWS_WITH(Img::read(write("read_trunc.inr", inr("XDIM=4\nYDIM=4\nZDIM=4\n", 10))), Catch::Contains("holds 10 bytes"));
  CHECK_THROWS_WITH(Img::read(write("read_zero.inr", inr("XDIM=0\nYDIM=4\nZDIM=4\n", 10))), Catch::Contains("dimensions"));
  CHECK_THROWS_WITH(Img::read(write("read_type.inr", inr("XDIM=1\nYDIM=1\nTYPE=float\nPIXSIZE=8 bits\n", 10))), Catch::Contains("voxel type"));
  CHECK_THROWS_WITH(Img::read(write("read_vx.inr", inr("XDIM=1\nYDIM=1\nVX=-1\n", 10))), Catch::Contains("voxel size VX"));
  CHECK_THROWS_WITH(Img::read(write("read_cpu.inr", inr("XDIM=1\nYDIM=1\nCPU=vax\n", 10))), Catch::Contains("byte order (CPU)"));
}
