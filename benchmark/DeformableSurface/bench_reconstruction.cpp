// Surface reconstruction from point clouds: the package's tangential flow
// (DS::reconstruct_by_tangential_flow, sequential and parallel) and intelligent balloon against CGAL's advancing front,
// scale-space and Poisson reconstructions, plus any peer meshes found on disk (Open3D's, written by
// scripts/bench_open3d.py), on the same clouds, with the same figures, in one table.
//
//   bench_reconstruction [--clouds a,b,...] [--samples N] [--time-limit S] [--edge-length F]
//                        [--repeat N] [--csv FILE] [--export-clouds DIR] [--peer-meshes DIR]
//                        [--write-meshes DIR]
//
// (--edge-length F: the package's runs with a target edge length of F times the average spacing
// instead of the default, to see the trade between the mesh's size and its accuracy. --repeat N:
// each method runs N times and the fastest run is reported, for timings on a busy machine.)
//
// Clouds, generated deterministically (std::mt19937, fixed seeds):
//   kitten       CGAL's points_3/kitten.xyz, 5210 points (its normals are ignored). No true surface
//                is known: the "true surface" figures use the points themselves.
//   bunny        35947 points uniform by area on meshes/bunny00.off, which is the true surface.
//   bunny_noisy  the same points plus Gaussian noise of standard deviation 0.2% of the bounding-box
//                diagonal on each coordinate independently (the displacement has an RMS length of
//                0.35% and a mean distance to the surface of about 0.16% of the diagonal).
//   tori8        eight disjoint tori of different radii and orientations on a 2x2x2 grid, 4750
//                points uniform by area on each (38000); the true surface is analytic.
//   mannequin    25000 points uniform by area on meshes/mannequin-devil.off (open: one boundary
//                loop), which is the true surface.
//   sheet        an open wavy sheet z = 0.1 sin(2x) cos(2y) over [-1, 1]^2 with a round hole of
//                radius 0.3, 6000 points at random (two boundary loops); analytic.
//   saturn       a unit sphere (8000 points, Fibonacci spiral) and a flat ring from radius 1 to 1.8
//                in its equatorial plane (4480 points at random): non-manifold along the equator;
//                analytic.
//
// Methods; the seconds and the memory are those from the points to the method's own output, a
// CGAL::Surface_mesh or a soup of triangles; a soup then goes through repair_polygon_soup +
// orient_polygon_soup + polygon_soup_to_polygon_mesh, timed apart (soup_to_mesh_seconds= in the
// notes):
//   ds_tangential_flow_seq/_par  DS::reconstruct_by_tangential_flow, default parameters; a visitor
//                                stops a run at --time-limit (the notes say so)
//   ds_intelligent_balloon_seq/_par  DS::Intelligent_balloon_3 as inflate_balloon runs it on points
//                                (automatic seeds, target edge 2% of the diagonal, one level of
//                                global subdivision), on the closed clouds kitten, bunny and
//                                bunny_noisy; stopped at --time-limit like the flow (not on tori8:
//                                its thinnest tubes, of radius about 2 point spacings, need an edge
//                                a quarter of the 2% of the diagonal, 16 times the vertices)
//   cgal_advancing_front         CGAL::advancing_front_surface_reconstruction, default parameters
//   cgal_scale_space             Scale_space_surface_reconstruction_3 as the manual's
//                                scale_space_manifold.cpp: 4 iterations of Weighted_PCA_smoother(10,
//                                200) (the scale from 10 neighbours on average, estimated on 200
//                                samples), then Alpha_shape_mesher at that scale with
//                                force_manifold; the mesh is at the smoothed scale (the smoother
//                                runs in parallel with TBB). The manual's default scale_space.cpp
//                                is not manifold: its soup, cut at the non-manifold edges, falls
//                                apart (13558 components on the bunny).
//   cgal_poisson                 CGAL::poisson_surface_reconstruction_delaunay with the manual's
//                                defaults; its time includes the normals it needs:
//                                jet_estimate_normals (24 neighbours) + mst_orient_normals (24),
//                                points left unoriented are dropped (as the manual's tutorial does),
//                                and the average spacing (6 neighbours)
//   any other name               DIR/<cloud>_<name>.ply|.off of --peer-meshes; its seconds and
//                                memory come from DIR/<cloud>_<name>.summary (key=value lines)
//
// Figures: seconds; peak resident growth during the run (MiB, heap trimmed before); vertices,
// faces, components, boundary loops, non-manifold edges, Euler characteristic, genus (closed
// manifold meshes only), all counted on the surface as written (the package's sheets welded along
// their junctions: DS::weld_junctions); distances
// in % of the cloud's bounding-box diagonal: from the points to the mesh (AABB tree) and from N
// points sampled uniformly on the mesh to the points (kd-tree), mean and max; mean distance from
// the mesh samples to the true surface and from N samples of the true surface to the mesh; the
// share of triangles whose smallest angle is below 20 degrees; what the soup repair did (polygons
// removed, non-manifold edges cut, vertices duplicated).
#include "../../examples/DeformableSurface/example_clouds.h"
#include "../../examples/DeformableSurface/example_support.h"
#include "bench_reconstruction_methods.h"
#include "bench_support.h"

#include <DeformableSurface/nonmanifold_junctions.h>
#include <DeformableSurface/point_set_field_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <utility>
#include <vector>

// the clouds' records, the methods and the figures of a row, shared with bench_robustness
using namespace ds_bench::reconstruction;

namespace {

constexpr double pi = 3.14159265358979323846;

// --- clouds (Cloud, bbox_diagonal and make_sampled_mesh in bench_reconstruction_methods.h) -----

// A torus of major radius R and minor radius r around the axis e3 through c.
struct Torus
{
  Point c;
  Vector e1, e2, e3;
  double R, r;

  double area() const { return 4 * pi * pi * R * r; }
  Point at(double u, double v) const
  {
    return c + ((R + r * std::cos(v)) * (std::cos(u) * e1 + std::sin(u) * e2) + r * std::sin(v) * e3);
  }
  double distance(const Point& p) const
  {
    const Vector q = p - c;
    const double x = q * e1, y = q * e2, z = q * e3;
    return std::abs(std::hypot(std::hypot(x, y) - R, z) - r);
  }
  // uniform by area: u uniform, v with density proportional to R + r cos v (rejection)
  Point sample(std::mt19937& rng) const
  {
    std::uniform_real_distribution<double> angle(0, 2 * pi), unit(0, 1);
    const double u = angle(rng);
    for(;;) {
      const double v = angle(rng);
      if(unit(rng) * (R + r) <= R + r * std::cos(v))
        return at(u, v);
    }
  }
};

std::vector<Torus> make_tori(std::mt19937& rng)
{
  // R + r <= 1.35 and centres 3.2 apart: at least 0.5 between two tori (10 sample spacings).
  const double R[8] = {1.00, 0.90, 0.80, 0.70, 0.60, 0.95, 0.75, 0.65};
  const double r[8] = {0.35, 0.20, 0.30, 0.15, 0.25, 0.30, 0.20, 0.25};
  std::normal_distribution<double> gauss(0, 1);
  std::vector<Torus> tori;
  for(int i = 0; i < 8; ++i) {
    Vector axis(gauss(rng), gauss(rng), gauss(rng));
    axis = axis / std::sqrt(axis.squared_length());
    Vector e1 = CGAL::cross_product(axis, std::abs(axis.x()) < 0.9 ? Vector(1, 0, 0) : Vector(0, 1, 0));
    e1 = e1 / std::sqrt(e1.squared_length());
    const Point c(3.2 * (i & 1), 3.2 * ((i >> 1) & 1), 3.2 * ((i >> 2) & 1));
    tori.push_back({c, e1, CGAL::cross_product(axis, e1), axis, R[i], r[i]});
  }
  return tori;
}

Cloud make_kitten(const std::string& path)
{
  Cloud cloud;
  cloud.name = "kitten";
  cloud.truth = "none known: the points";
  std::ifstream in(path);
  std::string line;
  while(std::getline(in, line)) {
    std::istringstream is(line);
    double x, y, z;  // the normals that follow are ignored
    if(is >> x >> y >> z)
      cloud.points.emplace_back(x, y, z);
  }
  if(cloud.points.empty())
    throw std::runtime_error("cannot read the points of '" + path + "'");
  cloud.diagonal = bbox_diagonal(cloud.points);
  return cloud;
}

// bunny (noise = 0) and bunny_noisy (noise = 0.002 of the diagonal per coordinate).
Cloud make_bunny(const std::string& path, const std::string& name, double noise, std::size_t samples)
{
  Cloud cloud = make_sampled_mesh(path, name, 35947, samples);
  if(noise > 0) {
    std::mt19937 rng(2);
    std::normal_distribution<double> gauss(0, noise * cloud.diagonal);
    for(Point& p : cloud.points)
      p = Point(p.x() + gauss(rng), p.y() + gauss(rng), p.z() + gauss(rng));
  }
  return cloud;
}

Cloud make_tori8(std::size_t samples)
{
  std::mt19937 rng(3);
  const auto tori = std::make_shared<std::vector<Torus> >(make_tori(rng));
  Cloud cloud;
  cloud.name = "tori8";
  cloud.truth = "8 analytic tori";
  for(const Torus& t : *tori)
    for(int i = 0; i < 4750; ++i)
      cloud.points.push_back(t.sample(rng));
  cloud.diagonal = bbox_diagonal(cloud.points);
  cloud.true_distance = [tori](const Point& p) {
    double d = std::numeric_limits<double>::infinity();
    for(const Torus& t : *tori)
      d = (std::min)(d, t.distance(p));
    return d;
  };
  std::vector<double> areas;
  for(const Torus& t : *tori)
    areas.push_back(t.area());
  std::discrete_distribution<std::size_t> which(areas.begin(), areas.end());
  std::mt19937 rng_truth(5);
  for(std::size_t i = 0; i < samples; ++i)
    cloud.true_samples.push_back((*tori)[which(rng_truth)].sample(rng_truth));
  return cloud;
}

// the wavy sheet with a hole (ds_example::sheet_with_hole_cloud): the distance to it is the
// vertical one inside its domain (slopes below 0.2: within 2% of the true distance), combined with
// the distance to the domain outside it
Cloud make_sheet(std::size_t samples)
{
  Cloud cloud;
  cloud.name = "sheet";
  cloud.truth = "analytic sheet with a hole";
  cloud.points = ds_example::sheet_with_hole_cloud<Point>();
  cloud.diagonal = bbox_diagonal(cloud.points);
  const auto height = [](double x, double y) { return 0.1 * std::sin(2 * x) * std::cos(2 * y); };
  cloud.true_distance = [height](const Point& p) {
    double x = (std::max)(-1.0, (std::min)(1.0, p.x())), y = (std::max)(-1.0, (std::min)(1.0, p.y()));
    const double r = std::hypot(x, y);
    if(r < 0.3) { // into the hole: its rim
      x = r > 0 ? 0.3 * x / r : 0.3;
      y = r > 0 ? 0.3 * y / r : 0;
    }
    return std::sqrt(CGAL::square(p.x() - x) + CGAL::square(p.y() - y) + CGAL::square(p.z() - height(x, y)));
  };
  cloud.true_samples = ds_example::sheet_with_hole_cloud<Point>(samples, 0.3, 5);
  return cloud;
}

// the sphere and its ring (ds_example::saturn_cloud)
Cloud make_saturn(std::size_t samples)
{
  Cloud cloud;
  cloud.name = "saturn";
  cloud.truth = "analytic sphere + ring";
  cloud.points = ds_example::saturn_cloud<Point>();
  cloud.diagonal = bbox_diagonal(cloud.points);
  cloud.true_distance = [](const Point& p) {
    const double sphere = std::abs(std::sqrt(CGAL::to_double((p - CGAL::ORIGIN).squared_length())) - 1);
    const double r = std::hypot(p.x(), p.y());
    const double ring = std::hypot(r - (std::max)(1.0, (std::min)(1.8, r)), p.z());
    return (std::min)(sphere, ring);
  };
  // the truth sampled by area: the sphere (4 pi) and the ring (pi (1.8^2 - 1))
  const std::size_t on_sphere = std::size_t(double(samples) * 4 / (4 + 1.8 * 1.8 - 1));
  cloud.true_samples = ds_example::saturn_cloud<Point>(on_sphere, 1.8, 5);
  return cloud;
}

// --- peer meshes (the polygon soups and the methods are in bench_reconstruction_methods.h) ------

// DIR/<cloud>_<method>.ply|.off by cloud name, for the names of `known`; the longest name wins
// (bunny_noisy_x belongs to bunny_noisy, not to bunny).
std::map<std::string, std::vector<fs::path> > find_peer_meshes(const std::string& dir, const std::vector<std::string>& known)
{
  std::map<std::string, std::vector<fs::path> > found;
  if(!fs::is_directory(dir))
    throw std::runtime_error("--peer-meshes: '" + dir + "' is not a directory");
  std::vector<fs::path> files;
  for(const auto& entry : fs::directory_iterator(dir))
    files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for(const fs::path& f : files) {
    const std::string ext = ds_example::extension(f.string()), stem = f.stem().string();
    if(ext != "ply" && ext != "off")
      continue;
    const std::string* best = nullptr;
    for(const std::string& name : known)
      if(stem.size() > name.size() + 1 && stem.compare(0, name.size() + 1, name + "_") == 0 &&
         (!best || name.size() > best->size()))
        best = &name;
    if(best)
      found[*best].push_back(f);
  }
  return found;
}

// A mesh written by a peer: its seconds and memory from <stem>.summary, if there.
Reconstruction load_peer_mesh(const fs::path& file, const std::string& method)
{
  Reconstruction r;
  r.method = method;
  std::ifstream summary(fs::path(file).replace_extension(".summary"));
  std::string line;
  while(std::getline(summary, line)) {
    const auto eq = line.find('=');
    if(eq == std::string::npos)
      continue;
    const std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    if(key == "seconds")
      r.seconds = std::stod(value);
    else if(key == "memory_mib")
      r.mib = std::stod(value);
    else if(key == "notes")
      r.notes = value;
  }
  std::vector<Point> points;
  std::vector<Polygon> polygons;
  try {
    if(!CGAL::IO::read_polygon_soup(file.string(), points, polygons))
      throw std::runtime_error("cannot read '" + file.string() + "'");
    r.repair = soup_to_mesh(std::move(points), std::move(polygons), r.mesh);
  } catch(const std::exception& e) {
    fail(r, e);
  }
  return r;
}

// --- figures ----------------------------------------------------------------------------------

template <class Field>
void add_row(ds_bench::Table& table, const Cloud& cloud, const Field& field, const Reconstruction& r, std::size_t samples)
{
  const Row_figures f = row_figures(cloud, field, r, samples);
  const DS::Soup_topology& t = f.topology;
  const double to_pct = 100.0 / cloud.diagonal;
  table.add(cloud.name, r.method, cell(r.seconds, 3), cell(r.mib, 1), t.vertices, t.faces, t.components, t.boundary_loops,
            t.nonmanifold_edges, t.euler_characteristic, f.closed_manifold ? std::to_string(f.genus) : std::string("-"),
            cell(f.points_to_mesh.mean * to_pct, 4), cell(f.points_to_mesh.max * to_pct, 4),
            cell(f.mesh_to_points.mean * to_pct, 4), cell(f.mesh_to_points.max * to_pct, 4),
            cell(f.mesh_to_true.mean * to_pct, 4), cell(f.true_to_mesh.mean * to_pct, 4), cell(100 * f.small_angles, 2),
            r.repair ? std::to_string(r.repair->removed_polygons) : std::string("-"),
            r.repair ? std::to_string(r.repair->nonmanifold_edges) : std::string("-"),
            r.repair ? std::to_string(r.repair->duplicated_vertices) : std::string("-"), r.notes.empty() ? "-" : r.notes);
}

void write_xyz(const std::string& path, const std::vector<Point>& points)
{
  std::ofstream out(path);
  out << std::setprecision(17);
  for(const Point& p : points)
    out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  if(!out)
    throw std::runtime_error("cannot write '" + path + "'");
}

} // namespace

int main(int argc, char** argv)
{
  const std::string all_clouds = "kitten,bunny,bunny_noisy,tori8,mannequin,sheet,saturn";
  ds_example::Command_line cl(
    "bench_reconstruction", "[options]",
    {{"clouds", "LIST", "comma-separated clouds among " + all_clouds, all_clouds},
     {"samples", "N", "points sampled on each mesh and on the true surface", "50000"},
     {"time-limit", "S", "seconds after which the package's visitor stops a run", "300"},
     {"edge-length", "F", "the package's target edge length in units of the average spacing (0: its default)", "0"},
     {"repeat", "N", "runs of each method; the fastest is reported", "1"},
     {"csv", "FILE", "write the table as CSV", ""},
     {"export-clouds", "DIR", "write each cloud as DIR/<cloud>.xyz (precision 17) and exit", ""},
     {"peer-meshes", "DIR", "also evaluate DIR/<cloud>_<method>.ply|.off (seconds from .summary)", ""},
     {"write-meshes", "DIR", "write each reconstruction as DIR/<cloud>_<method>.off", ""}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    if(cl.number_of_positionals() > 0)
      throw std::invalid_argument("unexpected argument '" + cl.positional(0, "") + "' (see --help)");
    const std::size_t samples = cl.get_as<std::size_t>("samples");
    if(samples == 0)
      throw std::invalid_argument("--samples must be positive");
    const double time_limit = cl.get_as<double>("time-limit");
    const double edge_length = cl.get_as<double>("edge-length");
    const unsigned repeats = cl.get_as<unsigned>("repeat");
    if(repeats == 0)
      throw std::invalid_argument("--repeat must be positive");
    if(!(edge_length >= 0))
      throw std::invalid_argument("--edge-length must not be negative");
    if(!(time_limit > 0))
      throw std::invalid_argument("--time-limit must be positive");

    std::vector<Cloud> clouds;
    for(const std::string& name : ds_bench::split(cl.get("clouds"), ',')) {
      const std::vector<std::string> known = ds_bench::split(all_clouds, ',');
      if(std::find(known.begin(), known.end(), name) == known.end())
        throw std::invalid_argument("unknown cloud '" + name + "' (known: " + all_clouds + ")");
      std::cerr << "cloud " << name << "\n";
      if(name == "kitten")
        clouds.push_back(make_kitten(ds_example::default_data("points_3/kitten.xyz")));
      else if(name == "bunny" || name == "bunny_noisy")
        clouds.push_back(make_bunny(ds_example::default_data("meshes/bunny00.off"), name, name == "bunny" ? 0.0 : 0.002, samples));
      else if(name == "tori8")
        clouds.push_back(make_tori8(samples));
      else if(name == "mannequin")
        clouds.push_back(make_sampled_mesh(ds_example::default_data("meshes/mannequin-devil.off"), name, 25000, samples));
      else if(name == "sheet")
        clouds.push_back(make_sheet(samples));
      else
        clouds.push_back(make_saturn(samples));
    }

    if(!cl.get("export-clouds").empty()) {
      fs::create_directories(cl.get("export-clouds"));
      for(const Cloud& c : clouds) {
        const std::string path = cl.get("export-clouds") + "/" + c.name + ".xyz";
        write_xyz(path, c.points);
        std::cerr << "wrote " << path << "\n";
      }
      return EXIT_SUCCESS;
    }
    const auto peers = cl.get("peer-meshes").empty() ? std::map<std::string, std::vector<fs::path> >()
                                                     : find_peer_meshes(cl.get("peer-meshes"), ds_bench::split(all_clouds, ','));
    if(!cl.get("write-meshes").empty())
      fs::create_directories(cl.get("write-meshes"));

    ds_bench::Table table({"cloud", "method", "seconds", "peak_mib", "vertices", "faces", "components",
                           "boundary_loops", "nonmanifold_edges", "euler", "genus", "pts_to_mesh_mean_pct", "pts_to_mesh_max_pct",
                           "mesh_to_pts_mean_pct", "mesh_to_pts_max_pct", "mesh_to_true_mean_pct",
                           "true_to_mesh_mean_pct", "min_angle_below_20_pct", "soup_removed_polygons",
                           "soup_nonmanifold_edges", "soup_duplicated_vertices", "notes"});
    ds_bench::Table cloud_table({"cloud", "points", "bbox_diagonal", "true_surface", "points_to_true_mean_pct"});
    for(const Cloud& cloud : clouds) {
      const DS::Point_set_field_3<K> field(cloud.points);
      cloud_table.add(cloud.name, cloud.points.size(), cloud.diagonal, cloud.truth,
                      cloud.true_distance
                        ? cell(100 * ds_bench::distance_stats(cloud.points, cloud.true_distance).mean / cloud.diagonal, 4)
                        : std::string("-"));
      std::vector<Reconstruction> results;
      const std::vector<Point>& pts = cloud.points;
      // (--edge-length in units of the average spacing, as the class computes it; outside the timing)
      const double target_edge_length = edge_length > 0 ? edge_length * CGAL::to_double(field.average_spacing(6)) : 0.0;
      for(bool parallel : {false, true})
        results.push_back(measure(parallel ? "ds_tangential_flow_par" : "ds_tangential_flow_seq", [&](Reconstruction& r) {
          r.notes = run_tangential_flow(pts, r, parallel, time_limit, target_edge_length);
        }, repeats));
      // the balloon inflates inside closed surfaces only
      if(cloud.name == "kitten" || cloud.name == "bunny" || cloud.name == "bunny_noisy")
        for(bool parallel : {false, true})
          results.push_back(measure(parallel ? "ds_intelligent_balloon_par" : "ds_intelligent_balloon_seq", [&](Reconstruction& r) {
            r.notes = run_balloon(pts, r, parallel, time_limit);
          }, repeats));
      results.push_back(measure("cgal_advancing_front", [&](Reconstruction& r) { run_advancing_front(pts, r); }, repeats));
      results.push_back(measure("cgal_scale_space", [&](Reconstruction& r) { run_scale_space(pts, r); }, repeats));
      results.push_back(measure("cgal_poisson", [&](Reconstruction& r) { run_poisson(pts, r); }, repeats));
      const auto it = peers.find(cloud.name);
      if(it != peers.end())
        for(const fs::path& f : it->second)
          results.push_back(load_peer_mesh(f, f.stem().string().substr(cloud.name.size() + 1)));
      for(const Reconstruction& r : results) {
        std::cerr << "  " << cloud.name << " " << r.method << ": " << cell(r.seconds, 3) << " s, "
                  << r.mesh.number_of_faces() << " faces" << (r.failed ? " (" + r.notes + ")" : "") << "\n";
        add_row(table, cloud, field, r, samples);
        if(!cl.get("write-meshes").empty() && !r.failed)
          DS::write_nonmanifold_soup(cl.get("write-meshes") + "/" + cloud.name + "_" + r.method + ".off", r.mesh, r.junctions);
      }
    }
    cloud_table.print(std::cout, "clouds (distances in % of the bounding-box diagonal)");
    table.print(std::cout, "surface reconstruction from points: seconds and peak_mib (peak resident growth) from the "
                           "points to the method's output (mesh or soup; soup_to_mesh apart), distances in % of the "
                           "cloud's bounding-box diagonal (" +
                             std::to_string(samples) + " samples per mesh and true surface; kitten's true surface = "
                             "its points), genus of closed meshes only");
    table.write_csv_if_asked(cl.get("csv"));
    return EXIT_SUCCESS;
  } catch(const std::exception& e) {
    std::cerr << "bench_reconstruction: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
