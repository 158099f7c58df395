# ---- the verdict of every corpus run, against a second evaluator -------------
set(GEOMETRY_WIDE "${PROJECT_SOURCE_DIR}/../shared/geometry-wide")
if(CAPMESH_WITH_OCC)
  set(_verdict_files "")
  foreach(dir "${GEOMETRY_CORPUS}" "${GEOMETRY_WIDE}")
    file(GLOB _files "${dir}/*.brep" "${dir}/*.stp" "${dir}/*.step" "${dir}/*.igs" "${dir}/*.iges")
    list(APPEND _verdict_files ${_files})
  endforeach()
  # Each file at 1/50 of its diagonal, and those under 200 faces at 1/200:
  # the exit code follows the mesh, and the mesh meets the corpus goal or is
  # listed, with its reason, in tests/data/corpus_goal_known.tsv.
  set(_known "${CMAKE_CURRENT_SOURCE_DIR}/data/corpus_goal_known.tsv")
  foreach(file IN LISTS _verdict_files)
    get_filename_component(name "${file}" NAME)
    add_test(NAME verdict_${name}
      COMMAND "${DEBIAN_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/cmake/corpus_verdict.py" $<TARGET_FILE:capmesh>
              $<TARGET_FILE:capmesh-bench-eval> "${file}" "${CMAKE_BINARY_DIR}/tests/verdict" --known "${_known}")
    set_tests_properties(verdict_${name} PROPERTIES LABELS "corpus" SKIP_RETURN_CODE 77 TIMEOUT 1800)
    add_test(NAME verdict200_${name}
      COMMAND "${DEBIAN_PYTHON3}" "${CMAKE_CURRENT_SOURCE_DIR}/cmake/corpus_verdict.py" $<TARGET_FILE:capmesh>
              $<TARGET_FILE:capmesh-bench-eval> "${file}" "${CMAKE_BINARY_DIR}/tests/verdict200" --known "${_known}"
              --divisions 200 --max-faces 200)
    set_tests_properties(verdict200_${name} PROPERTIES LABELS "corpus" SKIP_RETURN_CODE 77 TIMEOUT 1800)
  endforeach()
endif()
