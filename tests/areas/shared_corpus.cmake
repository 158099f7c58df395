# ---- what a run without the shared corpus leaves out ---------------------------
# The per-file corpus tests (check_kernel_*, mesh_quality_*, verdict_*) are
# defined from the files found at configure time. Without ../shared/geometry
# or ../shared/geometry-wide beside the checkout they are not defined at all,
# so one skipped test per missing folder says so and how many the run lacks.
foreach(dir "${GEOMETRY_CORPUS}" "${GEOMETRY_CORPUS}-wide")
  get_filename_component(_name "${dir}" NAME)
  file(GLOB _files "${dir}/*.brep" "${dir}/*.stp" "${dir}/*.step" "${dir}/*.igs" "${dir}/*.iges")
  if(NOT _files)
    add_test(NAME shared_corpus_${_name} COMMAND "${CMAKE_COMMAND}" -E echo
      "SKIPPED: no CAD files in ${dir}: its per-file tests (check-kernel, quality, verdicts) are not defined; put the shared corpus beside the checkout and configure again")
    set_tests_properties(shared_corpus_${_name} PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED: " LABELS "corpus")
  endif()
endforeach()
