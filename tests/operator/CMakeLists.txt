# The operator's web page (tools/operator, docs/operator.md): its node unit tests, and its
# tests in a real browser (Debian's Chromium through puppeteer-core, the WebXR emulation
# runtime iwer) against this build's teleop_onboard --robot sim --operator-page on
# 127.0.0.1. The npm packages come from tools/deps (npm ci of the committed lockfile); the
# tests run node directly, nothing is downloaded.
find_program(NODE node REQUIRED)
find_program(TELEOP_CHROMIUM NAMES chromium chromium-browser REQUIRED)
set(operator_dir ${PROJECT_SOURCE_DIR}/tools/operator)

# The unit tests' files, listed at configure time (re-globbed when one is added).
file(GLOB operator_unit_tests CONFIGURE_DEPENDS ${operator_dir}/test/*.test.mjs)
add_test(NAME OperatorPage.NodeUnitTests COMMAND ${NODE} --test ${operator_unit_tests}
         WORKING_DIRECTORY ${operator_dir})
set_tests_properties(OperatorPage.NodeUnitTests PROPERTIES TIMEOUT 120)

# One test file at a time: each starts its own teleop_onboard and Chromium. The screenshots
# (operator_headset.png, operator_desktop.png) are left in this build directory.
# One file at a time (each starts its own teleop_onboard and Chromium). Node 18's runner runs
# test files one after the other anyway; --test-concurrency says so from Node 20 on.
execute_process(COMMAND ${NODE} --version OUTPUT_VARIABLE node_version OUTPUT_STRIP_TRAILING_WHITESPACE)
string(REGEX REPLACE "^v([0-9]+).*" "\\1" node_major "${node_version}")
set(one_file_at_a_time "")
if(node_major GREATER_EQUAL 20)
  set(one_file_at_a_time --test-concurrency=1)
endif()
add_test(NAME OperatorPage.Browser
         COMMAND ${NODE} --test ${one_file_at_a_time} ${operator_dir}/test/browser/
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(OperatorPage.Browser PROPERTIES
  TIMEOUT 240
  RESOURCE_LOCK browser
  ENVIRONMENT "TELEOP_ONBOARD_EXE=$<TARGET_FILE:teleop_onboard>;TELEOP_SOURCE_DIR=${PROJECT_SOURCE_DIR};CHROMIUM=${TELEOP_CHROMIUM};TELEOP_SCREENSHOT_DIR=${CMAKE_CURRENT_BINARY_DIR}/screenshots")
