# One executable per public header (test_<header>.cpp, ctest name test_<header>), all linked to one
# Catch2 main compiled once.
find_package(Catch2 2 REQUIRED)

add_library(ds_catch_main OBJECT catch_main.cpp)
target_link_libraries(ds_catch_main PUBLIC Catch2::Catch2)

function(ds_add_test name)
  add_executable(${name} ${name}.cpp $<TARGET_OBJECTS:ds_catch_main>)
  target_link_libraries(${name} PRIVATE DeformableSurface::DeformableSurface Catch2::Catch2 ds_warnings)
  target_compile_definitions(${name} PRIVATE DS_DATA_DIR="${DS_DATA_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test)
  add_test(NAME ${name} COMMAND ${name})
endfunction()

ds_add_test(test_named_parameters)
ds_add_test(test_visitor)
ds_add_test(test_point_set_field_3)
ds_add_test(test_image_field_3)
ds_add_test(test_image_field_2)
ds_add_test(test_implicit_field_3)
ds_add_test(test_implicit_field_2)
ds_add_test(test_differential_operators)
ds_add_test(test_boundary_operators)
ds_add_test(test_subdivision)
ds_add_test(test_adaptive_refinement)
ds_add_test(test_mesh_relaxation)
ds_add_test(test_mesh_topology)
ds_add_test(test_nonmanifold_junctions)
ds_add_test(test_speed_functions)
ds_add_test(test_tangential_flow_reconstruction)
ds_add_test(test_level_set)
ds_add_test(test_intelligent_flow)
ds_add_test(test_intelligent_balloon)
ds_add_test(test_feature_recovery)
ds_add_test(test_active_contour_2)
ds_add_test(test_topology_adaptive_snake_2)
ds_add_test(test_lagrangian_dynamics)
ds_add_test(test_dynamic_subdivision_surface)
ds_add_test(test_topological_distance)
ds_add_test(test_mesh_segmentation)
ds_add_test(test_rubber_sweeper)
ds_add_test(test_assembly_deformation)
ds_add_test(test_oriented_particles)
ds_add_test(test_tensor_product_surface)
ds_add_test(test_parametric_surface)
ds_add_test(test_deformable_superquadric)
ds_add_test(test_swept_surface)
ds_add_test(test_dynamic_nurbs)
ds_add_test(test_probabilistic_fitting)
ds_add_test(test_bad_input)
# the table's cases in parts compiled apart (in parallel, and each lighter than the whole)
target_sources(test_bad_input PRIVATE test_bad_input_fields.cpp test_bad_input_toolkit.cpp test_bad_input_surfaces.cpp
                                      test_bad_input_dynamics.cpp test_bad_input_parametric.cpp)
ds_add_test(test_determinism)
target_compile_definitions(test_bad_input PRIVATE DS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
ds_add_test(test_shape_tracking)
ds_add_test(test_sketch_inflation)
ds_add_test(test_scalar_field_deformation)
ds_add_test(test_multi_view_reconstruction)

# The fuzz targets on their seeds and regression inputs.
add_subdirectory(fuzz)

# Not in a sanitizer build, which runs the library's code only.
if(NOT DS_SANITIZE)

# The installed package works for a consumer: install into a scratch prefix, then configure and
# build a small out-of-tree project that calls find_package(DeformableSurface).
add_test(NAME test_install
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DCOMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    -P ${PROJECT_SOURCE_DIR}/test/consumer/run_consumer_test.cmake)

# The figure renderer (Debian's matplotlib, /usr/bin/python3): a mesh with a border, and a point set.
add_test(NAME test_render_py
  COMMAND sh -c "/usr/bin/python3 '${PROJECT_SOURCE_DIR}/scripts/render.py' '${DS_DATA_DIR}/meshes/cube-ouvert.off' render_mesh.png --wireframe && test -s render_mesh.png && /usr/bin/python3 '${PROJECT_SOURCE_DIR}/scripts/render.py' '${DS_DATA_DIR}/points_3/kitten.xyz' render_points.png && test -s render_points.png && ! /usr/bin/python3 '${PROJECT_SOURCE_DIR}/scripts/render.py' /nonexistent.off bad.png 2>/dev/null"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

endif()

# The examples on their default data (when they are built).
if(DS_BUILD_EXAMPLES)

# The level-set examples on their default data: a short run each, the summary read back; a bad
# option fails with one line.
add_test(NAME test_level_set_examples
  COMMAND sh -c "'${CMAKE_BINARY_DIR}/bin/level_set_segmentation_2' '${DS_DATA_DIR}/images/coins.png' ls2.txt --iterations 60 --picture ls2.png > ls2.out && grep -q '^components=' ls2.out && grep -q '^iterations=60$' ls2.out && test -s ls2.txt && test -s ls2.png && '${CMAKE_BINARY_DIR}/bin/level_set_segmentation_2' '${DS_DATA_DIR}/images/coins.png' ls2s.txt --seed 60,50,4 --iterations 40 > ls2s.out && grep -q '^components=1$' ls2s.out && '${CMAKE_BINARY_DIR}/bin/level_set_segmentation_3' '${DS_DATA_DIR}/images/liver.inr.gz' ls3.off --iterations 8 --picture ls3.png > ls3.out && grep -q '^components=4$' ls3.out && grep -q '^genus=0$' ls3.out && test -s ls3.off && test -s ls3.png && ! '${CMAKE_BINARY_DIR}/bin/level_set_segmentation_3' --bogus 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/level_set_segmentation_2' /nonexistent.png 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/level_set_segmentation_3' --seed 1,2 2>/dev/null"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The intelligent-flow example on its default data (a short run) and on a seed given by the user;
# a seed outside the image and a bad option fail with one line.
add_test(NAME test_intelligent_flow_examples
  COMMAND sh -c "'${CMAKE_BINARY_DIR}/bin/segment_image_surface' '${DS_DATA_DIR}/images/skull_2.9.inr' if.off --iterations 40 > if.out && grep -q '^components=' if.out && grep -q '^genus=' if.out && grep -q '^steps=40$' if.out && grep -q '^refinement_levels=' if.out && grep -q '^refined_faces=' if.out && grep -q '^seconds=' if.out && test -s if.off && '${CMAKE_BINARY_DIR}/bin/segment_image_surface' '${DS_DATA_DIR}/images/skull_2.9.inr' ifs.off --seed 120,120,60 --iterations 20 > ifs.out && grep -q '^seeds=1$' ifs.out && '${CMAKE_BINARY_DIR}/bin/segment_image_surface' '${DS_DATA_DIR}/images/skull_2.9.inr' ifi.off --semi-implicit --iterations 10 > ifi.out && grep -q '^steps=10$' ifi.out && grep -q '^sharp_edges=' ifi.out && ! '${CMAKE_BINARY_DIR}/bin/segment_image_surface' --sharp-angle 5 --iterations 1 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/segment_image_surface' --fitting-tolerance 0 --iterations 1 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/segment_image_surface' --refinement-levels 9 --iterations 1 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/segment_image_surface' --seed 1000,0,0 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/segment_image_surface' --bogus 2>/dev/null"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The intelligent-balloon example on range data (points sampled on bunny00.off, short runs, one level
# of subdivision: every level written) and on its default image (a few steps); bad options fail with
# one line.
add_test(NAME test_intelligent_balloon_examples
  COMMAND sh -c "'${CMAKE_BINARY_DIR}/bin/inflate_balloon' '${DS_DATA_DIR}/meshes/bunny00.off' ib.off --samples 5000 --iterations 60 --levels 1 > ib.out && grep -q '^points=5000$' ib.out && grep -q '^levels=1$' ib.out && grep -q '^seeds=1$' ib.out && grep -q '^components=' ib.out && grep -q '^genus=' ib.out && grep -q '^seconds=' ib.out && test -s ib.off && test -s ib_L0.off && test -s ib_L1.off && '${CMAKE_BINARY_DIR}/bin/inflate_balloon' '${DS_DATA_DIR}/images/liver.inr.gz' ibl.off --iterations 5 --levels 0 > ibl.out && grep -q '^steps=5$' ibl.out && grep -q '^levels=0$' ibl.out && test -s ibl_L0.off && ! '${CMAKE_BINARY_DIR}/bin/inflate_balloon' --levels 5 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/inflate_balloon' --seed 1000,0,0 --iterations 1 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/inflate_balloon' /nonexistent.xyz 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/inflate_balloon' --bogus 2>/dev/null"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The snake, T-snake and dynamics examples on their default data: the snake locks onto the
# astronaut's face (converges), the T-snake splits around the coins (at least 20 contours), the
# cactus swings and settles on its static solution (plain and as a dynamic subdivision surface);
# bad options fail with one line.
add_test(NAME test_snake_examples
  COMMAND sh -c "'${CMAKE_BINARY_DIR}/bin/snake_2' '${DS_DATA_DIR}/images/astronaut.png' s2.txt --picture s2.png > s2.out && grep -q '^points=400$' s2.out && grep -q '^converged=1$' s2.out && grep -q '^seconds=' s2.out && test $(wc -l < s2.txt) -eq 400 && test -s s2.png && '${CMAKE_BINARY_DIR}/bin/snake_2' '${DS_DATA_DIR}/images/coins.png' s2c.txt --circle 60,50,30 --points 100 --iterations 50 --convergence 0 > s2c.out && grep -q '^iterations=50$' s2c.out && '${CMAKE_BINARY_DIR}/bin/tsnake_2' '${DS_DATA_DIR}/images/coins.png' ts.txt --picture ts.png > ts.out && awk -F= '/^components=/{found=1; ok=($2 >= 20)} END{exit !(found && ok)}' ts.out && grep -q '^converged=1$' ts.out && test -s ts.txt && test -s ts.png && '${CMAKE_BINARY_DIR}/bin/dynamic_surface' '${DS_DATA_DIR}/meshes/cactus.off' ds.off > ds.out && grep -q '^settled=1$' ds.out && awk -F= '/^overshoot=/{f=1; ok=($2 > 0.02)} END{exit !(f && ok)}' ds.out && awk -F= '/^static_error=/{f=1; ok=($2 < 1e-4)} END{exit !(f && ok)}' ds.out && test -s ds.off && '${CMAKE_BINARY_DIR}/bin/dynamic_surface' '${DS_DATA_DIR}/meshes/cactus.off' dss.off --subdivision 1 > dss.out && grep -q '^settled=1$' dss.out && grep -q '^faces=4944$' dss.out && ! '${CMAKE_BINARY_DIR}/bin/snake_2' --points 2 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/snake_2' --edge cubic 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/snake_2' /nonexistent.png 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/tsnake_2' --grid 0 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/dynamic_surface' --subdivision 6 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/dynamic_surface' --bogus 2>/dev/null"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The rubber sweeper example: the hand's thumb (the handle lands on the end of the path; the input's
# 1197 vertices come first and unmoved where G = 1), the paper's sphere with four index factors, the
# animation frames, the adaptive subdivision; a bad option and a path without points fail.
add_test(NAME test_rubber_sweeper_examples
  COMMAND sh -c "'${CMAKE_BINARY_DIR}/bin/rubber_sweeper' '${DS_DATA_DIR}/meshes/hand.off' rs.off --picture rs.png --frames 3 > rs.out && grep -q '^vertices=1197$' rs.out && grep -q '^handle_error=0$' rs.out && grep -q '^distance_seconds=' rs.out && grep -q '^deform_seconds=' rs.out && test -s rs.png && test -s rs_frame_000.off && test -s rs_frame_002.off && cmp -s rs_frame_002.off rs.off && '${CMAKE_BINARY_DIR}/bin/rubber_sweeper' --sphere sp.off --alphas 0.7,1,3,7 --picture sp.png > sp.out && test -s sp_a0.7.off && test -s sp_a1.off && test -s sp_a3.off && test -s sp_a7.off && test -s sp.png && grep -q '^handle_error=0$' sp.out && '${CMAKE_BINARY_DIR}/bin/rubber_sweeper' '${DS_DATA_DIR}/meshes/hand.off' rsr.off --max-edge 0.06 --smooth > rsr.out && ! grep -q '^new_vertices=0$' rsr.out && grep -q '^handle_error=0$' rsr.out && ! '${CMAKE_BINARY_DIR}/bin/rubber_sweeper' --bogus 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/rubber_sweeper' --path ';' 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/rubber_sweeper' --alpha 0 2>/dev/null"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The assembly deformation example: the generated shell assembly (three parts, the rib welded to the
# plate, the upper plate linked, the hole a form feature) and CGAL's elephant read as a soup; a bad
# box and an unknown option fail.
add_test(NAME test_assembly_examples
  COMMAND sh -c "'${CMAKE_BINARY_DIR}/bin/deform_assembly' generated da.off --picture da.png > da.out && grep -q '^parts=3$' da.out && grep -q '^form_features=1$' da.out && grep -q '^free_parts=0$' da.out && ! grep -q '^links=0$' da.out && grep -q '^preprocess_seconds=' da.out && grep -q '^solve_seconds=' da.out && test -s da.off && test -s da.png && '${CMAKE_BINARY_DIR}/bin/deform_assembly' '${DS_DATA_DIR}/meshes/elephant.off' el.off --link-distance 0 > el.out && grep -q '^vertices=2775$' el.out && grep -q '^parts=1$' el.out && test -s el.off && ! '${CMAKE_BINARY_DIR}/bin/deform_assembly' --fixed 1,0,0,0,1,1 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/deform_assembly' --bogus 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/deform_assembly' /nonexistent.off 2>/dev/null"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The oriented-particles example: the kitten (one closed mesh of genus 1), the folded sheet (one sheet,
# one border), the particles drawn as discs by render.py; bad options and a missing file fail.
add_test(NAME test_oriented_particles_examples
  COMMAND sh -c "'${CMAKE_BINARY_DIR}/bin/oriented_particles' '${DS_DATA_DIR}/points_3/kitten.xyz' op.off --particle-file op.ply --picture op.png > op.out && grep -q '^particles=' op.out && grep -q '^components=1$' op.out && grep -q '^boundary_loops=0$' op.out && grep -q '^genus=1$' op.out && grep -q '^steps=' op.out && grep -q '^seconds=' op.out && test -s op.off && test -s op.png && /usr/bin/python3 '${PROJECT_SOURCE_DIR}/scripts/render.py' op.ply op_discs.png --particles discs && test -s op_discs.png && '${CMAKE_BINARY_DIR}/bin/oriented_particles' x fold.off --fold > fold.out && grep -q '^particles=641$' fold.out && grep -q '^components=1$' fold.out && grep -q '^boundary_loops=1$' fold.out && grep -q '^steps=3000$' fold.out && ! '${CMAKE_BINARY_DIR}/bin/oriented_particles' --particles 2 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/oriented_particles' --bogus 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/oriented_particles' /nonexistent.xyz 2>/dev/null"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The superquadric example: a generated box is fitted square (e1, e2 < 0.3) with a closed output mesh,
# the summary read back; a bad option, too few points and a missing file fail with one line.
add_test(NAME test_superquadric_examples
  COMMAND sh -c "'${CMAKE_BINARY_DIR}/bin/fit_superquadric' box sqb.off --points 1500 --picture sqb.png > sqb.out && grep -q '^points=1500$' sqb.out && awk -F= '/^e1=/{f=1; ok=($2 < 0.3)} END{exit !(f && ok)}' sqb.out && awk -F= '/^e2=/{f=1; ok=($2 < 0.3)} END{exit !(f && ok)}' sqb.out && grep -q '^closed=1$' sqb.out && grep -q '^converged=1$' sqb.out && awk -F= '/^rms_distance=/{f=1; ok=($2 < 0.02)} END{exit !(f && ok)}' sqb.out && grep -q '^max_distance=' sqb.out && grep -q '^iterations=' sqb.out && grep -q '^seconds=' sqb.out && test -s sqb.off && test -s sqb.png && '${CMAKE_BINARY_DIR}/bin/fit_superquadric' cylinder sqc.off --points 1000 --local > sqc.out && grep -q '^local=1$' sqc.out && awk -F= '/^e2=/{f=1; ok=($2 > 0.9 && $2 < 1.1)} END{exit !(f && ok)}' sqc.out && ! '${CMAKE_BINARY_DIR}/bin/fit_superquadric' --bogus 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/fit_superquadric' box --points 5 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/fit_superquadric' /nonexistent.off 2>/dev/null"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The D-NURBS example: a patch fitted to CGAL's nefertiti.off lands within 1% of the size of the
# data (rms) with one boundary loop, by the fit and by the dynamics; bad options fail with one line.
add_test(NAME test_dynamic_nurbs_examples
  COMMAND sh -c "'${CMAKE_BINARY_DIR}/bin/fit_dynamic_nurbs' '${DS_DATA_DIR}/meshes/nefertiti.off' dn.off --points 1500 --control 8 --iterations 20 --picture dn.png > dn.out && grep -q '^points=1500$' dn.out && grep -q '^control_points=64$' dn.out && grep -q '^boundary_loops=1$' dn.out && awk -F= '/^rms_relative=/{f=1; ok=($2 < 0.01)} END{exit !(f && ok)}' dn.out && grep -q '^max_distance=' dn.out && grep -q '^seconds=' dn.out && test -s dn.off && test -s dn.png && '${CMAKE_BINARY_DIR}/bin/fit_dynamic_nurbs' '${DS_DATA_DIR}/meshes/nefertiti.off' dnd.off --points 1000 --control 6 --iterations 60 --dynamics > dnd.out && grep -q '^mode=dynamics$' dnd.out && awk -F= '/^rms_relative=/{f=1; ok=($2 < 0.01)} END{exit !(f && ok)}' dnd.out && ! '${CMAKE_BINARY_DIR}/bin/fit_dynamic_nurbs' --control 2 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/fit_dynamic_nurbs' --bogus 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/fit_dynamic_nurbs' /nonexistent.off 2>/dev/null"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The tracking example: the generated disc sequence is tracked within half a pixel (fit and filter)
# with a consistent filter (mean NIS near 3, 90% of the frames within the 95% bounds); the contour
# follows the silhouettes of the rotating bunny within a pixel; bad options fail with one line.
add_test(NAME test_probabilistic_fitting_examples
  COMMAND sh -c "'${CMAKE_BINARY_DIR}/bin/track_shape' disc --frames 20 --picture tsd.png > tsd.out && grep -q '^mode=disc$' tsd.out && grep -q '^frames=20$' tsd.out && awk -F= '/^fit_max_error=/{f=1; ok=($2 < 0.5)} END{exit !(f && ok)}' tsd.out && awk -F= '/^filter_max_error=/{f=1; ok=($2 < 0.5)} END{exit !(f && ok)}' tsd.out && awk -F= '/^mean_nis=/{f=1; ok=($2 > 1 && $2 < 6)} END{exit !(f && ok)}' tsd.out && awk -F= '/^nis_consistent=/{f=1; ok=($2 >= 0.9)} END{exit !(f && ok)}' tsd.out && grep -q '^seconds=' tsd.out && test -s tsd.png && '${CMAKE_BINARY_DIR}/bin/track_shape' silhouette --frames 8 --mesh '${DS_DATA_DIR}/meshes/bunny00.off' --picture tss.png > tss.out && grep -q '^mode=silhouette$' tss.out && grep -q '^points=80$' tss.out && awk -F= '/^mean_distance=/{f=1; ok=($2 < 1)} END{exit !(f && ok)}' tss.out && grep -q '^mean_nis_per_dof=' tss.out && test -s tss.png && ! '${CMAKE_BINARY_DIR}/bin/track_shape' square 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/track_shape' --frames 1 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/track_shape' --noise -1 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/track_shape' silhouette --mesh /nonexistent.off 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/track_shape' --bogus 2>/dev/null"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The surface-tracking example: the generated dividing cell (two components at the end, the vertex
# correspondence kept until the division, every frame within half a voxel of the true surface) and
# the translating ball (every frame keeps the vertices); bad options fail with one line.
add_test(NAME test_shape_tracking_examples
  COMMAND sh -c "'${CMAKE_BINARY_DIR}/bin/track_surface' --frames 12 --output tsf --picture tsf.png > tsf.out && grep -q '^frames=12$' tsf.out && grep -q '^components_first=1$' tsf.out && grep -q '^components_last=2$' tsf.out && awk -F= '/^correspondence_frames=/{f=1; ok=($2 >= 6)} END{exit !(f && ok)}' tsf.out && awk -F= '/^max_distance=/{f=1; ok=($2 < 0.5)} END{exit !(f && ok)}' tsf.out && grep -q '^seconds=' tsf.out && test -s tsf_000.off && test -s tsf_011.off && test -s tsf.png && '${CMAKE_BINARY_DIR}/bin/track_surface' --scene translate --frames 8 --output tst > tst.out && grep -q '^correspondence_frames=7$' tst.out && grep -q '^topology_changes=0$' tst.out && awk -F= '/^max_distance=/{f=1; ok=($2 < 0.5)} END{exit !(f && ok)}' tst.out && ! '${CMAKE_BINARY_DIR}/bin/track_surface' --scene bogus 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/track_surface' --frames 1 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/track_surface' /nonexistent.inr 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/track_surface' --bogus 2>/dev/null"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The multiple-view reconstruction example: the default textured torus from 12 rendered views (one
# component, genus 1, mean distance under 1% and largest under 10% of its size, a split opens its
# hole) with its picture, and the sphere (genus 0, all vertices within 2% of its radius); one view,
# too many levels for the images, a missing file and an unknown option fail with one line.
add_test(NAME test_multi_view_reconstruction_examples
  COMMAND sh -c "'${CMAKE_BINARY_DIR}/bin/reconstruct_multi_view' > mv.out 2>/dev/null && grep -q '^views=12$' mv.out && grep -q '^components=1$' mv.out && grep -q '^genus=1$' mv.out && grep -q '^levels=2$' mv.out && grep -q '^converged=1$' mv.out && grep -q '^steps=' mv.out && grep -q '^seconds=' mv.out && awk -F= '/^mean_distance=/{f=1; ok=($2 < 0.01)} END{exit !(f && ok)}' mv.out && awk -F= '/^max_distance=/{f=1; ok=($2 < 0.1)} END{exit !(f && ok)}' mv.out && ! grep -q '^splits=0$' mv.out && test -s multi_view.off && '${CMAKE_BINARY_DIR}/bin/reconstruct_multi_view' sphere mvs.off --picture mvs.png > mvs.out 2>/dev/null && grep -q '^components=1$' mvs.out && grep -q '^genus=0$' mvs.out && awk -F= '/^mean_distance=/{f=1; ok=($2 < 0.005)} END{exit !(f && ok)}' mvs.out && awk -F= '/^max_distance=/{f=1; ok=($2 < 0.02)} END{exit !(f && ok)}' mvs.out && test -s mvs.off && test -s mvs.png && ! '${CMAKE_BINARY_DIR}/bin/reconstruct_multi_view' torus mv1.off --views 1 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/reconstruct_multi_view' torus mv2.off --size 8 --levels 3 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/reconstruct_multi_view' /nonexistent.off 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/reconstruct_multi_view' --bogus 2>/dev/null"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The scalar-field design example on its default unit sphere: a bump and a dent of about R T (T =
# 0.2) along the normal, and a handle that merges once (genus 1), every edit written, the mesh
# without self-intersection and without triangles under 20 degrees; a shorter time gives a lower
# bump; a non-positive time, an open mesh, a missing file and an unknown option fail with one line.
add_test(NAME test_scalar_field_deformation_examples
  COMMAND sh -c "'${CMAKE_BINARY_DIR}/bin/design_shape' sphere ds.off --picture ds.png > ds.out && grep -q '^edits=3$' ds.out && grep -q '^input_genus=0$' ds.out && grep -q '^genus=1$' ds.out && grep -q '^merges=1$' ds.out && grep -q '^self_intersecting=0$' ds.out && awk -F= '/^small_angle_fraction=/{v=$2; f=1} END{exit !(f && v <= 0.05)}' ds.out && awk -F= '/^bump_height=/{v=$2} END{exit !(v > 0.18 && v < 0.2)}' ds.out && awk -F= '/^dent_depth=/{v=$2} END{exit !(v > 0.18 && v < 0.2)}' ds.out && grep -q '^min_angle=' ds.out && grep -q '^vertices=' ds.out && grep -q '^seconds=' ds.out && test -s ds.off && test -s ds_edit1.off && test -s ds_edit2.off && test -s ds_edit3.off && test -s ds.png && '${CMAKE_BINARY_DIR}/bin/design_shape' sphere dst.off --time 0.1 > dst.out && awk -F= '/^bump_height=/{v=$2} END{exit !(v > 0.095 && v < 0.1)}' dst.out && ! '${CMAKE_BINARY_DIR}/bin/design_shape' --time 0 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/design_shape' '${DS_DATA_DIR}/meshes/cube-ouvert.off' 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/design_shape' /nonexistent.off 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/design_shape' --bogus 2>/dev/null"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The sketch example on its generated strokes (a rounded star and a circle: two components of genus 0,
# stationary, outline within 5% of the largest inner distance of the strokes, mesh and picture
# written) and on a square ring given as a file (genus 1 at thickness 0.5); a zero thickness, a
# stroke that is not closed, an odd number of coordinates, a missing file and an unknown option
# fail with one line.
add_test(NAME test_sketch_inflation_examples
  COMMAND sh -c "'${CMAKE_BINARY_DIR}/bin/sketch_to_surface' generated sk.off --picture sk.png > sk.out && grep -q '^strokes=2$' sk.out && grep -q '^seeds=2$' sk.out && grep -q '^components=2$' sk.out && grep -q '^genus=0$' sk.out && grep -q '^converged=1$' sk.out && awk -F= '/^silhouette_error=/{f=1; ok=($2 < 0.05)} END{exit !(f && ok)}' sk.out && grep -q '^vertices=' sk.out && grep -q '^steps=' sk.out && grep -q '^seconds=' sk.out && test -s sk.off && test -s sk.png && echo 0 0 4 0 4 4 0 4 > sk_ring.txt && echo 1 1 3 1 3 3 1 3 >> sk_ring.txt && '${CMAKE_BINARY_DIR}/bin/sketch_to_surface' sk_ring.txt sk_ring.off --thickness 0.5 > sk_ring.out && grep -q '^strokes=2$' sk_ring.out && grep -q '^components=1$' sk_ring.out && grep -q '^genus=1$' sk_ring.out && test -s sk_ring.off && echo 0 0 1 0 2 0.1 3 0.3 4 0.6 5 1 > sk_open.txt && echo 0 0 1 > sk_odd.txt && ! '${CMAKE_BINARY_DIR}/bin/sketch_to_surface' --thickness 0 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/sketch_to_surface' sk_open.txt 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/sketch_to_surface' sk_odd.txt 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/sketch_to_surface' /nonexistent.txt 2>/dev/null && ! '${CMAKE_BINARY_DIR}/bin/sketch_to_surface' --bogus 2>/dev/null"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

endif()
