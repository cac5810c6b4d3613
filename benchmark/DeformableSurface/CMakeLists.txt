# Side-by-side comparisons with CGAL's (and other) peers; each prints one table and writes it as CSV.
ds_add_program(bench_point_set_field)
ds_add_program(bench_subdivision)
ds_add_program(bench_reconstruction)
ds_add_program(bench_level_set)
ds_add_program(bench_image_surface)
ds_add_program(bench_snake)
ds_add_program(bench_rubber_sweeper)
ds_add_program(bench_deformation)
