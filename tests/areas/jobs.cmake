# ---- jobs: the examples run and open in gmsh, every job matches the schema, bad jobs fail well ----
# The examples run in a copy of the tree, so their outputs stay out of the sources.
set(_tree "${CMAKE_BINARY_DIR}/tests/tree")
file(COPY "${PROJECT_SOURCE_DIR}/examples" DESTINATION "${_tree}" PATTERN ".gitignore" EXCLUDE)
file(COPY "${CMAKE_CURRENT_SOURCE_DIR}/data/box.step" DESTINATION "${_tree}/tests/data")
file(GLOB _jobs "${PROJECT_SOURCE_DIR}/examples/jobs/*.job.json")
file(GLOB _singular_jobs "${PROJECT_SOURCE_DIR}/examples/singularities/*.job.json")
foreach(job IN LISTS _jobs)
  get_filename_component(name "${job}" NAME)
  add_test(NAME job_example_${name}
    COMMAND "${CMAKE_COMMAND}" -DCAPMESH=$<TARGET_FILE:capmesh> -DJOB=${_tree}/examples/jobs/${name}
            -DGMSH=${GMSH_EXECUTABLE} -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/run_example_job.cmake")
  set_tests_properties(job_example_${name} PROPERTIES LABELS "smoke;cli;jobs")
  # Every output counts: meshes, the report and pictures.
  file(READ "${job}" _job_text)
  string(JSON _outputs LENGTH "${_job_text}" outputs)
  add_cli_test(job_validate_${name} ARGS validate "${job}" STDOUT "${name}: valid \\(${_outputs} outputs?\\)")
endforeach()
add_test(NAME job_examples_match_schema
  COMMAND ${DEBIAN_PYTHON3} "${CMAKE_CURRENT_SOURCE_DIR}/schema/validate_json.py"
          "${PROJECT_SOURCE_DIR}/schemas/job.schema.json" ${_jobs})
set_tests_properties(job_examples_match_schema PROPERTIES LABELS "smoke;jobs")
# The reports the example jobs write match schemas/report.schema.json.
add_test(NAME job_reports_match_schema
  COMMAND ${DEBIAN_PYTHON3} "${CMAKE_CURRENT_SOURCE_DIR}/schema/validate_json.py"
          "${PROJECT_SOURCE_DIR}/schemas/report.schema.json"
          "${_tree}/examples/jobs/fighter.report.json" "${_tree}/examples/jobs/torus.report.json"
          "${_tree}/examples/jobs/box.report.json")
set_tests_properties(job_reports_match_schema PROPERTIES LABELS "smoke;jobs"
  DEPENDS "job_example_fighter.job.json;job_example_torus_sizes.job.json;job_example_box_step.job.json")
# The singularity cases of the paper (examples/singularities/), each run with
# and without layers and held, around every singular point, to the row of
# tests/data/singular_thresholds.tsv. The OpenCASCADE cases read
# ../shared/geometry through a link beside the copied tree (occ_*), or the
# STEP exports of the NURBS examples shipped in examples/models/step (step_*).
file(COPY "${PROJECT_SOURCE_DIR}/examples/singularities" DESTINATION "${_tree}/examples" PATTERN ".gitignore" EXCLUDE)
if(EXISTS "${PROJECT_SOURCE_DIR}/../shared")
  file(CREATE_LINK "${PROJECT_SOURCE_DIR}/../shared" "${CMAKE_BINARY_DIR}/tests/shared" SYMBOLIC)
endif()
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/data/singular_thresholds.tsv" _singular_rows REGEX "^[^#]")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/data/singular_thresholds.tsv")
foreach(row IN LISTS _singular_rows)
  string(REPLACE "\t" ";" fields "${row}")
  list(GET fields 0 job)
  list(GET fields 1 angle)
  list(GET fields 2 gamma)
  list(GET fields 3 close)
  list(GET fields 4 inverted)
  list(GET fields 5 layers)
  if(job MATCHES "^(occ|step)_" AND NOT CAPMESH_WITH_OCC)
    continue()  # read through the occ kernel, which this build has not
  endif()
  add_test(NAME singular_${job}
    COMMAND ${DEBIAN_PYTHON3} "${CMAKE_CURRENT_SOURCE_DIR}/cmake/singular_case.py" $<TARGET_FILE:capmesh>
            "${_tree}/examples/singularities/${job}" ${angle} ${gamma} ${close} ${inverted} ${layers})
  set_tests_properties(singular_${job} PROPERTIES LABELS "singular" TIMEOUT 1800)
  if(job MATCHES "^occ_" AND NOT EXISTS "${GEOMETRY_CORPUS}")
    set_tests_properties(singular_${job} PROPERTIES ENVIRONMENT "CAPMESH_MISSING=${GEOMETRY_CORPUS}" SKIP_RETURN_CODE 77)
  endif()
endforeach()
add_test(NAME singular_jobs_match_schema
  COMMAND ${DEBIAN_PYTHON3} "${CMAKE_CURRENT_SOURCE_DIR}/schema/validate_json.py"
          "${PROJECT_SOURCE_DIR}/schemas/job.schema.json" ${_singular_jobs})
set_tests_properties(singular_jobs_match_schema PROPERTIES LABELS "smoke;jobs")

# Jobs that break the schema itself are rejected by Python's jsonschema too.
set(_bad_jobs "${CMAKE_CURRENT_SOURCE_DIR}/data/bad_jobs")
foreach(name 01_unknown_key 02_wrong_type 05_bad_size 06_negative_threads 09_no_outputs 13_unknown_format 17_bad_box
             18_wrong_version 22_missing_model_key)
  add_test(NAME job_schema_rejects_${name}
    COMMAND ${DEBIAN_PYTHON3} "${CMAKE_CURRENT_SOURCE_DIR}/schema/validate_json.py"
            "${PROJECT_SOURCE_DIR}/schemas/job.schema.json" "${_bad_jobs}/${name}.json")
  set_tests_properties(job_schema_rejects_${name} PROPERTIES WILL_FAIL ON LABELS "jobs")
endforeach()
file(STRINGS "${_bad_jobs}/expected.tsv" _rows REGEX "^[^#]")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_bad_jobs}/expected.tsv")
foreach(row IN LISTS _rows)
  string(REPLACE "\t" ";" row "${row}")
  list(GET row 0 file)
  list(GET row 1 rc)
  list(GET row 2 says)
  add_cli_test(job_bad_${file} ARGS validate "${_bad_jobs}/${file}" RC ${rc}
    STDERR "^capmesh: [^\n]*${file}: ${says}[^\n]*\n$")
endforeach()
# run refuses the same jobs the same way, and writes nothing.
foreach(case "04_unknown_mesher.json;3" "07_missing_output_folder.json;2" "11_bad_mesher_parameter.json;2")
  list(GET case 0 file)
  list(GET case 1 rc)
  add_cli_test(job_run_bad_${file} ARGS run "${_bad_jobs}/${file}" RC ${rc} STDERR "^capmesh: [^\n]*${file}: /")
endforeach()
add_test(NAME job_failures_write_nothing COMMAND sh -c "! ls '${_bad_jobs}'/*.msh 2>/dev/null | grep -q .")
set_tests_properties(job_failures_write_nothing PROPERTIES LABELS "jobs" DEPENDS "job_run_bad_04_unknown_mesher.json")
