// Scaling of reconstruction and deformation to millions of points / vertices: time and peak
// memory at each size, and the growth from one size to the next against n log n. Goals: the time
// grows no faster than n log n, the memory stays under 1 KiB per point (vertex).
//
//   bench_scale [--sizes N,N,...] [--entries a,b,...] [--time-limit S] [--memory-limit GIB] [--csv FILE]
//
// Entries (each at every size n of --sizes, default 1000000,5000000):
//   point_set_field      DS::Point_set_field_3 (Parallel_if_available_tag) built on n points and all
//                        its tangent planes (tangent_planes(), 5 neighbours, the default): the
//                        kd-tree and the local fits every model on points starts with
//   tangential_flow      DS::reconstruct_by_tangential_flow (Parallel_if_available_tag, default
//                        parameters) on the same n points; a visitor stops it at --time-limit
//                        (reported as cancelled, with how many points no front reached)
// The points: n uniform by area on CGAL's meshes/bunny00.off (closed, genus 0), fixed seed.
//   rubber_sweeper       DS::Rubber_sweeper_deformation_3 (Parallel_if_available_tag) on a mesh of
//                        about n vertices: one handle (the vertex farthest along x) on a bent
//                        trajectory a fifth of the mesh long, as bench_rubber_sweeper: preprocess()
//                        (the handle's distances and parameters over the whole mesh) + one deform()
//                        pass. The package's interactive deformation of large meshes.
//   lagrangian_dynamics  DS::Lagrangian_dynamics_3 (cotangent membrane, backward Euler, the
//                        defaults) on the same mesh, its top 5% along z fixed, under gravity (a
//                        force field of 0.1 times the mesh's height per unit area): the
//                        construction (Laplacian, mass, the system) + 10 steps, the first of
//                        which factorizes the sparse system (Eigen's SimplicialLDLT).
//                        The package's global, implicit deformation: its cost is the sparse
//                        factorization.
// The mesh: CGAL's meshes/homer.off (4930 vertices, closed) Loop-subdivided the number of times
// whose vertex count is nearest to n (by ratio): 4 times = 1.26M vertices, 5 times = 5.04M; it
// is built before the runs (not timed).
//
// Figures: seconds (wall clock) and cpu_seconds (user + system of all threads: on a shared
// machine the wall clock also counts the waits for a core, so the growth is measured on the CPU
// time); peak_mib, the growth of the peak resident size during the run (heap trimmed before; the
// input points or mesh are not counted); bytes_per_n = peak growth / n; from one size to the next
// of an entry: time_ratio (of the CPU seconds), n_log_n_ratio = (n2 ln n2) / (n1 ln n1) with the
// actual n, and whether the time grew within it. --memory-limit caps the address space of the
// process (setrlimit RLIMIT_AS; default: what it uses plus 90% of the memory available at the
// start, MemAvailable) so that a run needing more than the machine has fails with std::bad_alloc,
// reported as out_of_memory, instead of taking the machine down (the cap is in the table's title);
// a run stopped at --time-limit is reported as such.
#include "../../examples/DeformableSurface/example_support.h"
#include "bench_support.h"

#include <DeformableSurface/lagrangian_dynamics.h>
#include <DeformableSurface/point_set_field_3.h>
#include <DeformableSurface/rubber_sweeper.h>
#include <DeformableSurface/tangential_flow_reconstruction.h>
#include <DeformableSurface/visitor.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/subdivision_method_3.h>

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <new>
#include <sstream>
#include <string>
#include <vector>

namespace DS = CGAL::Deformable_surface;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Vector = K::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;
using VD = Mesh::Vertex_index;

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
const char* const all_entries = "point_set_field,tangential_flow,rubber_sweeper,lagrangian_dynamics";

struct Row
{
  std::string entry;
  std::size_t requested = 0; // the size asked for
  std::size_t n = 0;         // points or vertices
  double seconds = nan;
  double cpu_seconds = nan;  // user + system, all threads
  double mib = nan;          // peak resident growth
  std::string notes;         // no commas (CSV)
  bool failed = false;
};

// The user + system CPU seconds of the process so far (all threads).
double cpu_seconds()
{
  struct rusage usage;
  if(getrusage(RUSAGE_SELF, &usage) != 0)
    return nan;
  return double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

Row make_row(const std::string& entry, std::size_t requested, std::size_t n)
{
  Row r;
  r.entry = entry;
  r.requested = requested;
  r.n = n;
  return r;
}

// Runs `run(notes)` and fills in its time and the peak memory it added; an exception (out of
// memory included) becomes a note.
template <class Run>
void measure(Row& row, const Run& run)
{
  ds_bench::release_free_memory();
  const bool peak_ok = ds_bench::reset_peak_resident();
  const double m0 = ds_bench::resident_mib();
  const double t0 = ds_bench::now_seconds(), c0 = cpu_seconds();
  try {
    row.notes = run();
  } catch(const std::bad_alloc&) {
    row.failed = true;
    row.notes = "out_of_memory (more than --memory-limit)";
  } catch(const std::exception& e) {
    row.failed = true;
    row.notes = std::string("failed: ") + e.what();
  }
  row.seconds = ds_bench::now_seconds() - t0;
  row.cpu_seconds = cpu_seconds() - c0;
  if(peak_ok)
    row.mib = ds_bench::peak_resident_mib() - m0;
  for(char& c : row.notes)
    c = c == ',' ? ';' : c == '\n' ? ' ' : c;
  std::cerr << "  " << row.entry << " n=" << row.n << ": " << ds_bench::fixed(row.seconds, 2) << " s (cpu "
            << ds_bench::fixed(row.cpu_seconds, 2) << " s), "
            << ds_bench::fixed(row.mib, 0) << " MiB peak growth, " << row.notes << "\n";
}

Mesh read_mesh(const std::string& path)
{
  Mesh m;
  if(!CGAL::IO::read_polygon_mesh(path, m) || m.is_empty() || !CGAL::is_triangle_mesh(m))
    throw std::runtime_error("cannot read a triangle mesh from '" + path + "'");
  return m;
}

// The number of Loop subdivisions of a mesh of `v0` vertices (and `e0` edges, `f0` faces) whose
// vertex count is nearest to `n` by ratio; `vertices` receives that count.
unsigned loop_levels_for(std::size_t n, std::size_t v0, std::size_t e0, std::size_t f0, std::size_t& vertices)
{
  double v = double(v0), e = double(e0), f = double(f0);
  unsigned best = 0;
  double best_error = std::abs(std::log(v / double(n)));
  vertices = v0;
  for(unsigned level = 1; level <= 8; ++level) {
    v += e; // a new vertex per edge
    e = 2 * e + 3 * f;
    f *= 4;
    const double error = std::abs(std::log(v / double(n)));
    if(error < best_error) {
      best_error = error;
      best = level;
      vertices = std::size_t(v);
    }
  }
  return best;
}

std::string run_point_set_field(const std::vector<Point>& points)
{
  DS::Point_set_field_3<K> field(points);
  const auto planes = field.tangent_planes();
  std::ostringstream os;
  os << "tangent_planes=" << planes.size() << " neighbors=" << field.number_of_neighbors();
  return os.str();
}

std::string run_tangential_flow(const std::vector<Point>& points, double time_limit)
{
  const double t0 = ds_bench::now_seconds();
  const auto in_time = [t0, time_limit](const DS::Step_report&) { return ds_bench::now_seconds() - t0 < time_limit; };
  Mesh mesh;
  const DS::Tangential_flow_status s = DS::reconstruct_by_tangential_flow(points, mesh, CGAL::parameters::visitor(in_time));
  std::ostringstream os;
  os << "construct_s=" << ds_bench::fixed(ds_bench::now_seconds() - t0 - s.seconds, 2)
     << " run_s=" << ds_bench::fixed(s.seconds, 2) << " iterations=" << s.iterations << " seeds=" << s.seeds
     << " vertices=" << s.vertices << " faces=" << s.faces << " components=" << s.components
     << " boundary_loops=" << s.boundary_loops << " unvisited=" << s.unvisited_points
     << " converged=" << (s.converged ? "yes" : "no");
  if(s.cancelled)
    os << " cancelled_at_time_limit";
  return os.str();
}

std::string run_rubber_sweeper(Mesh& m)
{
  const ds_bench::Sweeper_handle<Mesh> handle = ds_bench::sweeper_handle(m);
  const VD h = handle.vertex;
  const double size = handle.size;
  const DS::Cubic_spline_trajectory_3<K> path(handle.trajectory());
  const double t0 = ds_bench::now_seconds();
  DS::Rubber_sweeper_deformation_3<Mesh> sweeper(m);
  sweeper.add_handle(h, path, DS::parameters::index_factor(3.0));
  sweeper.preprocess();
  const double t1 = ds_bench::now_seconds();
  sweeper.deform(1);
  const double t2 = ds_bench::now_seconds();
  const double distance = std::sqrt(CGAL::squared_distance(m.point(h), path.point(1)));
  sweeper.reset(); // the mesh as it was, for the next entry
  const double t3 = ds_bench::now_seconds();
  std::ostringstream os;
  os << "setup_and_preprocess_s=" << ds_bench::fixed(t1 - t0, 3) << " deform_pass_s=" << ds_bench::fixed(t2 - t1, 3)
     << " reset_s=" << ds_bench::fixed(t3 - t2, 3) << " handle_to_target=" << ds_bench::fixed(distance / size, 6);
  return os.str();
}

std::string run_lagrangian_dynamics(Mesh& m)
{
  CGAL::Bbox_3 box;
  for(VD v : vertices(m))
    box += m.point(v).bbox();
  const double top = box.zmax() - 0.05 * (box.zmax() - box.zmin());
  auto fixed = m.add_property_map<VD, bool>("v:bench_fixed", false).first;
  std::size_t n_fixed = 0;
  for(VD v : vertices(m))
    if(m.point(v).z() > top) {
      put(fixed, v, true);
      ++n_fixed;
    }
  const std::vector<Point> rest(m.points().begin(), m.points().end());
  const double t0 = ds_bench::now_seconds();
  double t1 = t0, t2 = t0;
  {
    DS::Lagrangian_dynamics_3<Mesh> dynamics(m, CGAL::parameters::vertex_is_constrained_map(fixed));
    const double g = 0.1 * (box.zmax() - box.zmin());
    dynamics.set_force_field([g](const Point&, const Vector&) { return Vector(0, 0, -g); });
    t1 = ds_bench::now_seconds();
    dynamics.step(); // factorizes
    t2 = ds_bench::now_seconds();
    for(int i = 1; i < 10; ++i)
      dynamics.step();
  }
  const double t3 = ds_bench::now_seconds();
  double sag = 0;
  for(VD v : vertices(m))
    sag = (std::max)(sag, rest[std::size_t(v)].z() - m.point(v).z());
  // the mesh as it was, for the next entry
  for(VD v : vertices(m))
    m.point(v) = rest[std::size_t(v)];
  m.remove_property_map(fixed);
  std::ostringstream os;
  os << "construct_s=" << ds_bench::fixed(t1 - t0, 2) << " first_step_with_factorization_s=" << ds_bench::fixed(t2 - t1, 2)
     << " next_9_steps_s=" << ds_bench::fixed(t3 - t2, 2) << " fixed=" << n_fixed
     << " largest_sag_over_height=" << ds_bench::fixed(sag / (box.zmax() - box.zmin()), 6);
  return os.str();
}

// A field of /proc/self/status or /proc/meminfo in GiB (its kB value), 0 if unknown.
double proc_gib(const char* file, const std::string& field)
{
  std::ifstream in(file);
  std::string key;
  while(in >> key) {
    if(key == field) {
      double kib = 0;
      in >> kib;
      return kib / (1024.0 * 1024.0);
    }
    in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  }
  return 0;
}

// Caps the address space at `gib` GiB; "auto": the address space in use plus 90% of the memory
// available now (MemAvailable), 0: no cap. Returns the cap (0: none).
double limit_memory(const std::string& option)
{
  double gib = 0;
  if(option == "auto")
    gib = proc_gib("/proc/self/status", "VmSize:") + 0.9 * proc_gib("/proc/meminfo", "MemAvailable:");
  else {
    std::size_t pos = 0;
    try {
      gib = std::stod(option, &pos);
    } catch(const std::exception&) {
      pos = 0;
    }
    if(pos != option.size() || !(gib >= 0))
      throw std::invalid_argument("--memory-limit: '" + option + "' is neither auto nor a number of GiB");
  }
  if(!(gib > 0))
    return 0;
  struct rlimit limit;
  limit.rlim_cur = limit.rlim_max = rlim_t(gib * 1024.0 * 1024.0 * 1024.0);
  if(setrlimit(RLIMIT_AS, &limit) != 0) {
    std::cerr << "bench_scale: the system refused the address-space cap; running without it\n";
    return 0;
  }
  return gib;
}

} // namespace

int main(int argc, char** argv)
{
  ds_example::Command_line cl(
    "bench_scale", "[options]",
    {{"sizes", "N,N,...", "numbers of points / vertices, in increasing order", "1000000,5000000"},
     {"entries", "LIST", std::string("comma-separated entries among ") + all_entries, all_entries},
     {"points-mesh", "FILE", "the mesh the points are sampled on", ds_example::default_data("meshes/bunny00.off")},
     {"deformation-mesh", "FILE", "the mesh Loop-subdivided for the deformations",
      ds_example::default_data("meshes/homer.off")},
     {"time-limit", "S", "seconds after which the tangential flow's visitor stops a run", "1200"},
     {"memory-limit", "GIB", "address-space cap in GiB (auto: in use + 90% of the available memory; 0: none)", "auto"},
     {"csv", "FILE", "write the table as CSV", ""}});
  try {
    if(!cl.parse(argc, argv))
      return EXIT_SUCCESS;
    if(cl.number_of_positionals() > 0)
      throw std::invalid_argument("unexpected argument '" + cl.positional(0, "") + "' (see --help)");
    std::vector<std::size_t> sizes;
    for(const std::string& s : ds_bench::split(cl.get("sizes"), ',')) {
      std::size_t pos = 0;
      unsigned long long v = 0;
      try {
        v = std::stoull(s, &pos);
      } catch(const std::exception&) {
        pos = 0;
      }
      if(pos != s.size() || v < 1000)
        throw std::invalid_argument("--sizes: '" + s + "' is not a size of at least 1000");
      if(!sizes.empty() && v <= sizes.back())
        throw std::invalid_argument("--sizes must be increasing");
      sizes.push_back(std::size_t(v));
    }
    if(sizes.empty())
      throw std::invalid_argument("--sizes is empty");
    const std::vector<std::string> known = ds_bench::split(all_entries, ',');
    const std::vector<std::string> entries = ds_bench::split(cl.get("entries"), ',');
    if(entries.empty())
      throw std::invalid_argument("--entries is empty");
    for(const std::string& e : entries)
      if(std::find(known.begin(), known.end(), e) == known.end())
        throw std::invalid_argument("unknown entry '" + e + "' (known: " + all_entries + ")");
    const auto wanted = [&](const char* e) { return std::find(entries.begin(), entries.end(), e) != entries.end(); };
    const double time_limit = cl.get_as<double>("time-limit");
    if(!(time_limit > 0))
      throw std::invalid_argument("--time-limit must be positive");
    const double memory_cap = limit_memory(cl.get("memory-limit"));
    std::cerr << "address-space cap: " << (memory_cap > 0 ? ds_bench::fixed(memory_cap, 1) + " GiB" : "none") << "\n";

    const Mesh points_mesh = read_mesh(cl.get("points-mesh"));
    const Mesh base = read_mesh(cl.get("deformation-mesh"));
    std::vector<Row> rows;
    for(const std::size_t n : sizes) {
      std::cerr << "size " << n << "\n";
      if(wanted("point_set_field") || wanted("tangential_flow")) {
        const std::vector<Point> points = ds_bench::sample_uniformly(points_mesh, n, 1);
        if(wanted("point_set_field")) {
          rows.push_back(make_row("point_set_field", n, points.size()));
          measure(rows.back(), [&] { return run_point_set_field(points); });
        }
        if(wanted("tangential_flow")) {
          rows.push_back(make_row("tangential_flow", n, points.size()));
          measure(rows.back(), [&] { return run_tangential_flow(points, time_limit); });
        }
      }
      if(wanted("rubber_sweeper") || wanted("lagrangian_dynamics")) {
        std::size_t expected = 0;
        const unsigned levels = loop_levels_for(n, num_vertices(base), num_edges(base), num_faces(base), expected);
        Mesh m = base;
        try {
          if(levels > 0)
            CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(levels));
        } catch(const std::bad_alloc&) {
          for(const char* e : {"rubber_sweeper", "lagrangian_dynamics"})
            if(wanted(e)) {
              rows.push_back(make_row(e, n, expected));
              rows.back().failed = true;
              rows.back().notes = "out_of_memory while subdividing the mesh";
            }
          continue;
        }
        std::cerr << "  mesh: " << levels << " Loop subdivisions: " << num_vertices(m) << " vertices\n";
        const std::string what = "loop_levels=" + std::to_string(levels) + " ";
        if(wanted("rubber_sweeper")) {
          rows.push_back(make_row("rubber_sweeper", n, num_vertices(m)));
          measure(rows.back(), [&] { return what + run_rubber_sweeper(m); });
        }
        if(wanted("lagrangian_dynamics")) {
          rows.push_back(make_row("lagrangian_dynamics", n, num_vertices(m)));
          measure(rows.back(), [&] { return what + run_lagrangian_dynamics(m); });
        }
      }
    }

    ds_bench::Table table({"entry", "size", "n", "seconds", "cpu_seconds", "peak_mib", "bytes_per_n", "under_1_kib_per_n",
                           "time_ratio", "n_log_n_ratio", "within_n_log_n", "notes"});
    std::map<std::string, const Row*> previous;
    for(const std::string& e : known)
      for(const Row& r : rows) {
        if(r.entry != e)
          continue;
        const double bytes = r.mib * 1024.0 * 1024.0 / double(r.n);
        std::string time_ratio = "-", nlogn = "-", within = "-";
        const auto it = previous.find(e);
        if(it != previous.end() && !r.failed && !it->second->failed) {
          const double n1 = double(it->second->n), n2 = double(r.n);
          const double tr = r.cpu_seconds / it->second->cpu_seconds, nr = n2 * std::log(n2) / (n1 * std::log(n1));
          time_ratio = ds_bench::fixed(tr, 2);
          nlogn = ds_bench::fixed(nr, 2);
          within = tr <= nr ? "yes" : "no";
        }
        const bool measured = !r.failed && std::isfinite(bytes);
        table.add(r.entry, r.requested, r.n, ds_bench::fixed(r.seconds, 2), ds_bench::fixed(r.cpu_seconds, 2),
                  measured ? ds_bench::fixed(r.mib, 0) : "-",
                  measured ? ds_bench::fixed(bytes, 0) : "-", measured ? (bytes < 1024 ? "yes" : "no") : "-", time_ratio,
                  nlogn, within, r.notes.empty() ? "-" : r.notes);
        previous[e] = &r;
      }
    std::ostringstream title;
    title << "scaling: seconds (wall), cpu_seconds (all threads) and peak_mib (peak resident growth; input not "
             "counted) per entry and size, "
             "bytes_per_n = peak growth / n, time_ratio = cpu_seconds over those of the previous size and n_log_n_ratio = "
             "(n2 ln n2) / (n1 ln n1); goals: within n log n, under 1 KiB per point (vertex); address-space cap "
          << (memory_cap > 0 ? ds_bench::fixed(memory_cap, 1) + " GiB" : "none");
    table.print(std::cout, title.str());
    table.write_csv_if_asked(cl.get("csv"));
    return EXIT_SUCCESS;
  } catch(const std::exception& e) {
    std::cerr << "bench_scale: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
