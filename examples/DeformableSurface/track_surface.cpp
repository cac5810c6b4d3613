// Shape tracking with the intelligent flow: the surface of a moving, deforming object through a
// sequence of 3D images. Each frame's surface starts from the previous one (translated by the
// motion of the frames before) and flows onto the frame's iso-surface; while the topology stays,
// the flow only smooths tangentially, so the vertices keep their identity and their positions over
// the frames are trajectories on the object's surface.
//
//   track_surface [frame.inr|.inr.gz]... [--scene divide|translate] [--frames N] [--iso VALUE]
//                 [--edge-length E] [--no-prediction] [--remesh] [--output PREFIX] [--picture FILE]
//
// Without files, a generated scene of 64 x 48 x 48 unit voxels: `divide` (default) a cell that
// drifts along x, stretches into a peanut and divides into two daughters that move apart;
// `translate` a ball that moves along a curve and pulsates. The first frame is segmented from
// automatic seeds. Every frame's surface is written as PREFIX_000.off, PREFIX_001.off, ...; the
// summary gives the frames that kept the vertex correspondence, the topology changes and, for a
// generated scene, the distances (in voxels) of the vertices to the true surface.
#include "example_images.h"
#include "example_support.h"

#include <DeformableSurface/image_field_3.h>
#include <DeformableSurface/mesh_topology.h>
#include <DeformableSurface/shape_tracking.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Image = DS::Image_field_3<K>;
using Sdf = std::function<double(const Point&)>;

namespace {

double ball(const Point& p, double x, double y, double z, double r)
{
  return std::sqrt(CGAL::square(p.x() - x) + CGAL::square(p.y() - y) + CGAL::square(p.z() - z)) - r;
}

// the signed distance of the scene's object at frame f of n (negative inside)
Sdf scene_sdf(const std::string& scene, std::size_t f, std::size_t n)
{
  const double t = n > 1 ? double(f) / double(n - 1) : 0.0;
  if(scene == "translate") {
    const double x = 18 + 28 * t, y = 24 + 6 * std::sin(2 * CGAL_PI * t), z = 24 + 4 * std::sin(CGAL_PI * t);
    const double r = 9 + 1.5 * std::sin(2 * CGAL_PI * t);
    return [=](const Point& p) { return ball(p, x, y, z, r); };
  }
  // the mother cell drifts along x; its two halves separate from 0 to 26 voxels, each half of
  // radius 9 shrinking to 8: the neck pinches once the separation passes twice the radius
  const double x = 26 + 10 * t, s = 26 * t, r = 9 - t;
  return [=](const Point& p) { return (std::min)(ball(p, x - s / 2, 24, 24, r), ball(p, x + s / 2, 24, 24, r)); };
}

Image scene_image(const Sdf& sdf)
{
  const std::size_t nx = 64, n = 48;
  std::vector<double> v(nx * n * n);
  for(std::size_t k = 0; k < n; ++k)
    for(std::size_t j = 0; j < n; ++j)
      for(std::size_t i = 0; i < nx; ++i)
        v[i + nx * (j + n * k)] = std::clamp(0.5 - sdf(Point(double(i), double(j), double(k))), 0.0, 1.0);
  return Image({nx, n, n}, {1, 1, 1}, Point(0, 0, 0), v);
}

std::string frame_name(const std::string& prefix, std::size_t f)
{
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "_%03zu.off", f);
  return prefix + buffer;
}

} // namespace

int main(int argc, char** argv)
{
  ds_example::Command_line cl(
    "track_surface", "[frame.inr|.inr.gz]... [options]",
    {{"scene", "NAME", "without files, the generated scene: divide or translate", "divide"},
     {"frames", "N", "the frames of the generated scene (at least 2)", "12"},
     {"iso", "VALUE", "the iso-value of the object's surface", "0.5"},
     {"edge-length", "E", "the target edge length, in voxels", "1.5"},
     {"no-prediction", "", "start each frame from the previous surface as it is (no motion prediction)", ""},
     {"remesh", "", "relax with splits, collapses and flips (the vertices lose their identity)", ""},
     {"output", "PREFIX", "the frames' surfaces go to PREFIX_000.off, PREFIX_001.off, ...", "tracked"},
     {"picture", "FILE", "a PNG of the first, middle and last surfaces and of vertex trajectories", ""}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    const std::string scene = cl.get("scene");
    if(scene != "divide" && scene != "translate")
      throw std::invalid_argument("unknown scene '" + scene + "' (divide or translate)");
    const std::size_t n = cl.get_as<std::size_t>("frames");
    const double iso = cl.get_as<double>("iso"), edge = cl.get_as<double>("edge-length");
    if(!(edge > 0))
      throw std::invalid_argument("--edge-length must be positive");
    std::vector<Image> frames;
    std::vector<Sdf> truth;
    if(cl.number_of_positionals() > 0) {
      for(std::size_t i = 0; i < cl.number_of_positionals(); ++i)
        frames.push_back(Image::read(cl.positional(i, "")));
    } else {
      if(n < 2)
        throw std::invalid_argument("--frames must be at least 2");
      for(std::size_t f = 0; f < n; ++f) {
        truth.push_back(scene_sdf(scene, f, n));
        frames.push_back(scene_image(truth.back()));
      }
    }
    const auto& sp = frames.front().spacing();
    const double voxel = (std::min)({sp[0], sp[1], sp[2]});
    std::cerr << frames.size() << " frames of " << frames.front().dimensions()[0] << " x " << frames.front().dimensions()[1]
              << " x " << frames.front().dimensions()[2] << " voxels\n";

    ds_example::Timer timer;
    Mesh mesh;
    std::vector<Mesh> surfaces;
    const DS::Shape_tracking_status status = DS::track_surface(
      frames, iso, mesh, std::back_inserter(surfaces),
      DS::parameters::target_edge_length(edge * voxel, DS::parameters::motion_prediction(!cl.has("no-prediction"),
      DS::parameters::keep_connectivity(!cl.has("remesh")))));
    const double seconds = timer.seconds();

    std::size_t changes = 0;
    double max_distance = 0, mean_distance = 0;
    for(std::size_t f = 0; f < surfaces.size(); ++f) {
      const DS::Tracked_frame& r = status.frames[f];
      const DS::Mesh_topology t = DS::mesh_topology(surfaces[f]);
      changes += r.topology_changes;
      double frame_max = 0, frame_mean = 0;
      if(!truth.empty()) {
        for(auto v : surfaces[f].vertices()) {
          const double d = std::abs(truth[f](surfaces[f].point(v))) / voxel;
          frame_max = (std::max)(frame_max, d);
          frame_mean += d;
        }
        frame_mean /= double(surfaces[f].number_of_vertices());
        max_distance = (std::max)(max_distance, frame_max);
        mean_distance += frame_mean / double(surfaces.size());
      }
      std::cerr << "frame " << f << ": " << r.steps << " steps, " << t.vertices << " vertices, " << t.components
                << " component(s), genus " << t.genus << (r.correspondence ? ", same vertices" : ", new vertices")
                << (r.topology_changes > 0 ? ", topology changed" : "") << ", motion (" << r.motion[0] << ", "
                << r.motion[1] << ", " << r.motion[2] << ")";
      if(!truth.empty())
        std::cerr << ", distance mean " << frame_mean << " max " << frame_max << " voxels";
      std::cerr << '\n';
      const std::string path = frame_name(cl.get("output"), f);
      Mesh out = surfaces[f];
      out.collect_garbage();
      if(!CGAL::IO::write_polygon_mesh(path, out, CGAL::parameters::stream_precision(17)))
        throw std::runtime_error("cannot write '" + path + "'");
    }
    std::cerr << "wrote " << frame_name(cl.get("output"), 0) << " ... " << frame_name(cl.get("output"), surfaces.size() - 1) << '\n';

    if(cl.has("picture")) {
      // four frames side by side along z, seen from the side; stripes painted (by the height of
      // the vertices) on the surface of the frame where a run of frames that keep the vertex
      // correspondence starts travel with the vertices through the run: blue and yellow for the
      // first run, green and pink after a topology change
      ds_example::Mesh_picture picture(10, -90, 900, 700);
      const std::size_t last = surfaces.size() - 1;
      const std::size_t shown[4] = {0, last / 3, (2 * last) / 3, last};
      CGAL::Bbox_3 extent;
      for(const Mesh& m : surfaces)
        for(auto v : m.vertices())
          extent += m.point(v).bbox();
      const double gap = 1.25 * (extent.zmax() - extent.zmin());
      for(int k = 0; k < 4; ++k) {
        const Mesh& m = surfaces[shown[k]];
        std::size_t run = shown[k]; // the first frame of the run of shown[k]
        while(run > 0 && status.frames[run].correspondence)
          --run;
        const bool first_run = run == 0;
        const Mesh& painted = surfaces[run];
        const double dz = -gap * k;
        for(auto f : m.faces()) {
          std::array<ds_example::Mesh_picture::P3, 3> c;
          int i = 0;
          double height = 0;
          for(auto v : CGAL::vertices_around_face(m.halfedge(f), m)) {
            const Point& p = m.point(v);
            c[std::size_t(i++)] = {p.x(), p.y(), p.z() + dz};
            height += painted.point(v).z() / 3;
          }
          const bool even = long(std::floor(height / (3 * voxel))) % 2 == 0;
          const std::array<unsigned char, 3> colour =
            first_run ? (even ? std::array<unsigned char, 3>{90, 140, 220} : std::array<unsigned char, 3>{240, 200, 120})
                      : (even ? std::array<unsigned char, 3>{110, 190, 110} : std::array<unsigned char, 3>{230, 140, 170});
          picture.add_triangle(c[0], c[1], c[2], colour);
        }
      }
      picture.write(cl.get("picture"));
      std::cerr << "wrote " << cl.get("picture") << " (frames " << shown[0] << ", " << shown[1] << ", " << shown[2]
                << ", " << shown[3] << ")\n";
    }

    const DS::Mesh_topology first = DS::mesh_topology(surfaces.front()), final = DS::mesh_topology(surfaces.back());
    ds_example::summary("frames", surfaces.size());
    ds_example::summary("vertices_first", first.vertices);
    ds_example::summary("vertices_last", final.vertices);
    ds_example::summary("components_first", first.components);
    ds_example::summary("components_last", final.components);
    ds_example::summary("correspondence_frames", status.frames_with_correspondence);
    ds_example::summary("topology_changes", changes);
    if(!truth.empty()) {
      ds_example::summary("mean_distance", mean_distance);
      ds_example::summary("max_distance", max_distance);
    }
    ds_example::summary("seconds", seconds);
    return EXIT_SUCCESS;
  } catch(const std::exception& e) {
    std::cerr << "track_surface: " << e.what() << '\n';
    return EXIT_FAILURE;
  }
}
