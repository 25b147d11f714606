# docker/nginx/nginx.conf in front of three real terrain-server replicas, on loopback, with
# Debian's nginx (the test installs it with apt-get if it is missing). No Docker engine needed.
# The Python suite needs the venv of scripts/python-env.sh (.venv).
add_test(NAME docker_nginx
  COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(docker_nginx PROPERTIES
  ENVIRONMENT "TERRAIN_SERVER=$<TARGET_FILE:terrain-server>"
  TIMEOUT 240)

# docker/validate.py: the static cross-checks of the Dockerfile, compose file, nginx config and
# Kubernetes manifests, then the real binary started with their flags and asked their probes.
add_test(NAME docker_validate
  COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${PROJECT_SOURCE_DIR}/docker/validate.py $<TARGET_FILE:terrain-server>)
set_tests_properties(docker_validate PROPERTIES TIMEOUT 60)
