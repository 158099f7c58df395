# cmake -DCAPMESH=exe -DMODEL=file -DOUT=dir -DGAMMA=0.95 -DBAND=0.95 [-DSINGULAR=ON] [-DKNOWN=reason]
#       -P mesh_meets_thresholds.cmake
# Meshes MODEL at the default size (1/50 of the bounding-box diagonal) with a
# report, and holds it to the goal: no defect in the host's verdict (so exit
# 0: no inverted or crossing triangle, no crack, no unforced angle under 10
# degrees, every face covered), mean gamma >= GAMMA and a share of edges in
# [h/sqrt2, h sqrt2] of the target >= BAND. SINGULAR models are held to the
# verdict alone. The exit code must be the report's verdict: 0 for "ok", 1 for
# "degraded". A KNOWN model (tests/data/corpus_known.tsv) misses the goal for
# the reason given: the test passes while it still misses and fails once it
# meets the goal, so that its line is removed.
get_filename_component(name "${MODEL}" NAME)
file(MAKE_DIRECTORY "${OUT}")
set(msh "${OUT}/${name}.msh")
set(json "${OUT}/${name}.report.json")
file(REMOVE "${json}")
execute_process(COMMAND "${CAPMESH}" mesh "${MODEL}" -o "${msh}" --report "${json}" --threads 2
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 600)
if(NOT rc EQUAL 0 AND NOT rc EQUAL 1)
  message(FATAL_ERROR "capmesh mesh ${MODEL} exited with ${rc}\n${out}\n${err}")
endif()
file(READ "${json}" report)
string(JSON status GET "${report}" status)
if((rc EQUAL 0 AND NOT status STREQUAL "ok") OR (rc EQUAL 1 AND NOT status STREQUAL "degraded"))
  message(FATAL_ERROR "${name}: exit ${rc} but the report says \"${status}\"\n${err}")
endif()
string(JSON gamma GET "${report}" overall gamma mean)
string(JSON band GET "${report}" overall band_share)
string(JSON defects LENGTH "${report}" overall defects)
set(problems "")
if(defects GREATER 0)
  math(EXPR last "${defects} - 1")
  foreach(i RANGE ${last})
    string(JSON class GET "${report}" overall defects ${i} class)
    string(JSON count GET "${report}" overall defects ${i} count)
    string(APPEND problems "${count} ${class}; ")
  endforeach()
endif()
if(NOT SINGULAR)
  if(gamma LESS GAMMA)
    string(APPEND problems "mean gamma ${gamma} < ${GAMMA}; ")
  endif()
  if(band LESS BAND)
    string(APPEND problems "edges in band ${band} < ${BAND}; ")
  endif()
endif()
message(STATUS "${name}: exit ${rc}, gamma ${gamma}, band ${band}; ${problems}")
if(KNOWN)
  if(NOT problems)
    message(FATAL_ERROR "${name} meets the goal now: remove its line from tests/data/corpus_known.tsv")
  endif()
  message(STATUS "${name} misses the goal, as known: ${KNOWN}")
elseif(problems)
  message(FATAL_ERROR "${name}: ${problems}\n${err}")
endif()
