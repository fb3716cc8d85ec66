# The viewer in headless Chromium (chromium, chromium-driver, python3-selenium). Screenshots
# of the replay, the live run and the malformed-trace error are left in
# build/tests/browser/artifacts/. Skipped (exit 77) only when Chromium or Selenium is missing.
find_program(COLLBING_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT COLLBING_SYSTEM_PYTHON)
  find_program(COLLBING_SYSTEM_PYTHON python3)
endif()
if(COLLBING_SYSTEM_PYTHON)
  add_test(NAME "browser: the viewer replays a trace and follows a live run in Chromium"
           COMMAND ${COLLBING_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/viewer_test.py
                   $<TARGET_FILE:collbing> ${CMAKE_CURRENT_BINARY_DIR}/artifacts
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties("browser: the viewer replays a trace and follows a live run in Chromium"
                       PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS browser)
endif()
