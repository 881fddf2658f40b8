# The Python package as users install it, outside the source tree:
#  1. `cmake --install` into a temporary prefix (component python): Debian's python3 imports it
#     from <prefix>/lib/python3.X/dist-packages and runs a mission;
#  2. `pip install --no-build-isolation .` into a virtual environment that sees Debian's packages,
#     packaging the module this build made (RBSO_PREBUILT_MODULE), and the same.
# -DSOURCE_DIR -DBINARY_DIR -DWORK_DIR -DPYTHON -DMODULE -DSITE (lib/python3.X/dist-packages)
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err WORKING_DIRECTORY "${WORK_DIR}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()
set(check "import rbso, sys; r = rbso.run(sys.argv[1], seed=1); assert r['targets_found'] >= 1, r; \
assert r.trajectory.shape[1] == 20; print(rbso.__file__, r)")

run(${CMAKE_COMMAND} --install "${BINARY_DIR}" --prefix "${WORK_DIR}/prefix" --component python)
run(${CMAKE_COMMAND} -E env "PYTHONPATH=${WORK_DIR}/prefix/${SITE}" ${PYTHON} -c "${check}" "${SOURCE_DIR}/maps/paper.yaml")

run(${PYTHON} -m venv --system-site-packages "${WORK_DIR}/venv")
run(${CMAKE_COMMAND} -E env "RBSO_PREBUILT_MODULE=${MODULE}" "${WORK_DIR}/venv/bin/pip" install --no-build-isolation
    --no-index --no-deps "${SOURCE_DIR}")
run("${WORK_DIR}/venv/bin/python" -c "${check}" "${SOURCE_DIR}/maps/paper.yaml")
