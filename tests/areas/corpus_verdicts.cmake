# ---- the verdict of every corpus run, against a second evaluator -------------
set(GEOMETRY_WIDE "${PROJECT_SOURCE_DIR}/../shared/geometry-wide")
if(CAPMESH_WITH_OCC)
  set(_verdict_files "")
  foreach(dir "${GEOMETRY_CORPUS}" "${GEOMETRY_WIDE}")
    file(GLOB _files "${dir}/*.brep" "${dir}/*.stp" "${dir}/*.step" "${dir}/*.igs" "${dir}/*.iges")
    list(APPEND _verdict_files ${_files})
  endforeach()
  foreach(file IN LISTS _verdict_files)
    get_filename_component(name "${file}" NAME)
    add_test(NAME verdict_${name}
      COMMAND "${DEBIAN_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/cmake/corpus_verdict.py" $<TARGET_FILE:capmesh>
              $<TARGET_FILE:capmesh-bench-eval> "${file}" "${CMAKE_BINARY_DIR}/tests/verdict")
    set_tests_properties(verdict_${name} PROPERTIES LABELS "corpus" SKIP_RETURN_CODE 77 TIMEOUT 1800)
  endforeach()
endif()
