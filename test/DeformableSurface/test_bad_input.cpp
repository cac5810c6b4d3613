// Copyright (c) 2026 DeformableSurface contributors.
// Bad input sent to every public entry point of the package: the table (test_bad_input.h, its cases
// in test_bad_input_*.cpp), each case run in its own section, and a check that every public header
// of include/DeformableSurface has cases in the table.

#include "test_bad_input.h"

// ------------------------------------------------------------------------------------------- the table

namespace ds_bad_input {

Table make_table()
{
  Table t;
  add_field_cases(t);
  add_speed_cases(t);
  add_reader_cases(t);
  add_operator_cases(t);
  add_mesh_tool_cases(t);
  add_tangential_flow_cases(t);
  add_level_set_cases(t);
  add_flow_cases(t);
  add_balloon_cases(t);
  add_tracking_cases(t);
  add_snake_cases(t);
  add_dynamics_cases(t);
  add_parametric_cases(t);
  add_sketch_cases(t);
  add_scalar_field_cases(t);
  add_multi_view_cases(t);
  return t;
}

} // namespace ds_bad_input

// ------------------------------------------------------------------------------------------- runs

namespace {

using namespace ds_bad_input;

// Every case of the table, one section each (named by header, entry point, kind and input).
TEST_CASE("bad input: every case of the table", "[bad_input]")
{
  const Table table = make_table();
  REQUIRE(!table.empty());
  for(const Entry& e : table) {
    if(e.expect.outcome == Outcome::pending)
      continue;
    DYNAMIC_SECTION(e.header << " | " << e.entry << " | " << kind_name(e.kind) << " | " << e.input)
    {
      e.run(e.expect);
    }
  }
}

// Whether a header declares a public entry point: a documented class or function (`\ingroup`).
bool has_public_entry(const std::filesystem::path& header)
{
  std::ifstream in(header);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return text.find("\\ingroup") != std::string::npos;
}

// Every public header has cases in the table. A header in the pending list is accepted without
// cases only while it does not exist or declares no public entry point yet.
TEST_CASE("bad input: every public header has cases in the table", "[bad_input]")
{
  const std::filesystem::path dir = std::filesystem::path(DS_SOURCE_DIR) / "include" / "DeformableSurface";
  REQUIRE(std::filesystem::is_directory(dir));
  const Table table = make_table();
  std::set<std::string> covered, pending;
  for(const Entry& e : table)
    (e.expect.outcome == Outcome::pending ? pending : covered).insert(e.header);

  std::set<std::string> headers;
  for(const auto& f : std::filesystem::directory_iterator(dir))
    if(f.is_regular_file() && f.path().extension() == ".h")
      headers.insert(f.path().filename().string());
  REQUIRE(headers.size() >= 30);

  for(const std::string& h : headers)
    if(!covered.count(h) && !pending.count(h))
      FAIL_CHECK(h << " has no entry in the bad-input table");
  // no entry names a header that does not exist (the examples' readers excepted)
  for(const std::string& h : covered)
    if(h.rfind("example_", 0) != 0)
      CHECK(headers.count(h) == 1);
  // a pending header has no cases yet, and a header with cases is not pending
  for(const std::string& h : pending)
    CHECK(covered.count(h) == 0);
}

// A pending header is accepted without cases ONLY while it does not exist or declares no public
// entry point: once it does, this fails until its cases replace its pending entry in the table.
TEST_CASE("bad input: the pending headers are not written yet", "[bad_input]")
{
  const std::filesystem::path dir = std::filesystem::path(DS_SOURCE_DIR) / "include" / "DeformableSurface";
  for(const Entry& e : make_table())
    if(e.expect.outcome == Outcome::pending) {
      INFO(e.header << " is pending, but it now declares public entry points: add its cases to the table");
      CHECK(!has_public_entry(dir / e.header));
    }
}

} // namespace

