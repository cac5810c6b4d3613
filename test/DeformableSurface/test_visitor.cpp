#include <DeformableSurface/visitor.h>

#include <catch2/catch.hpp>

#include <functional>
#include <sstream>
#include <string>

namespace DS = CGAL::Deformable_surface;

namespace {
struct Counting
{
  int steps = 0, finished = 0, topology = 0;
  bool operator()(const DS::Step_report& r) { ++steps; return r.iteration < 3; }
  void on_finish(const DS::Step_report&) { ++finished; }
  void on_topology_change(const DS::Step_report&) { ++topology; }
};
// a run loop as the engines write it
template <class Visitor>
std::size_t run(Visitor& v, std::size_t max_steps)
{
  DS::Step_report r;
  r.maximum_iterations = max_steps;
  while(r.iteration < max_steps) {
    ++r.iteration;
    r.active = 10 * r.iteration;
    if(r.iteration == 2)
      DS::internal::visit_topology_change(v, r);
    if(!DS::internal::visit_step(v, r))
      break;
  }
  DS::internal::visit_finish(v, r);
  return r.iteration;
}
} // namespace

TEST_CASE("visitors stop runs and get the optional hooks", "[visitor]")
{
  Counting c;
  CHECK(run(c, 100) == 3);
  CHECK(c.steps == 3);
  CHECK(c.finished == 1);
  CHECK(c.topology == 1);
  // through std::ref, the caller's visitor is the one called, hooks included
  Counting caller;
  auto ref = std::ref(caller);
  CHECK(run(ref, 100) == 3);
  CHECK(caller.finished == 1);
  CHECK(caller.topology == 1);
  DS::Default_visitor d; // no hooks: compiles and never stops
  CHECK(run(d, 50) == 50);
  CHECK(DS::internal::Has_on_finish<Counting>::value);
  CHECK(!DS::internal::Has_on_finish<DS::Default_visitor>::value);
}

TEST_CASE("the progress bar prints the state", "[visitor]")
{
  std::ostringstream os;
  DS::Progress_bar_visitor bar(os, "growing", 3600.0); // a long interval: only the first and last steps print
  CHECK(run(bar, 40) == 40);
  const std::string s = os.str();
  CHECK(bar.number_of_prints() == 3); // first step, last step, finish
  CHECK(s.find("growing [") != std::string::npos);
  CHECK(s.find("100% step 40/40") != std::string::npos);
  CHECK(s.find("active=400") != std::string::npos);
  CHECK(s.back() == '\n');
  // without a maximum
  std::ostringstream os2;
  DS::Progress_bar_visitor open(os2);
  DS::Step_report r;
  r.iteration = 7;
  r.energy = 0.5;
  open(r);
  CHECK(os2.str().find("step 7 active=0 energy=0.5") != std::string::npos);
}
