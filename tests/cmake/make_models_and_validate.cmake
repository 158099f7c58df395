# Makes every NURBS primitive with `capmesh make-model` and validates each file
# against schemas/nurbs-model.schema.json with Python's jsonschema, an
# independent validator. Then checks the validator rejects schema-invalid files.
# -DCAPMESH=<exe> -DPYTHON=<python3> -DSOURCE_DIR=<repo> -DWORK_DIR=<scratch>
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(kinds cone sphere octant triangle blade cylinder torus plane fighter)
set(files "")
foreach(kind IN LISTS kinds)
  execute_process(COMMAND "${CAPMESH}" make-model ${kind} -o "${WORK_DIR}/${kind}.json"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "make-model ${kind} failed (${rc}): ${out}${err}")
  endif()
  list(APPEND files "${WORK_DIR}/${kind}.json")
endforeach()
set(validate "${SOURCE_DIR}/tests/schema/validate_json.py")
set(schema "${SOURCE_DIR}/schemas/nurbs-model.schema.json")
file(GLOB shipped "${SOURCE_DIR}/examples/models/*.json")
execute_process(COMMAND "${PYTHON}" "${validate}" "${schema}" ${files} ${shipped}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "schema validation failed:\n${out}${err}")
endif()
message(STATUS "${out}")
# The validator must also say no: these break the schema itself.
foreach(bad 03_wrong_format.json 17_bad_sense.json 16_missing_member.json 21_degenerate_with_curve.json)
  execute_process(COMMAND "${PYTHON}" "${validate}" "${schema}" "${SOURCE_DIR}/tests/data/bad_models/${bad}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc EQUAL 0)
    message(FATAL_ERROR "the schema accepted ${bad}:\n${out}${err}")
  endif()
endforeach()
