# The report page in headless Chromium (label `browser`): Debian's python3 and chromium, which
# `./run.sh test` and `./run.sh browser` install. The screenshot goes to test-artifacts/.
add_test(NAME browser.report_page
         COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/report_page_test.py"
         WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
set_tests_properties(browser.report_page PROPERTIES LABELS browser TIMEOUT 300
                     ENVIRONMENT "AERL_BINARY=$<TARGET_FILE:aerl>;AERL_DATA_DIR=${PROJECT_SOURCE_DIR}/data;AERL_ARTIFACTS=${PROJECT_BINARY_DIR}/test-artifacts")
