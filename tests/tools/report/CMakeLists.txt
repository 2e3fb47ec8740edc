# tools/report: traces, thumbnails and the HTML pages.
invd_test(test_run_trace run_trace_test.cpp invd_report invd_loop)
invd_test(test_html_report html_report_test.cpp invd_report invd_loop)
if(TARGET invdrive)
  # report.html in headless Chromium; a test that cannot get the browser is reported as skipped.
  add_executable(test_report_browser report_browser_test.cpp)
  target_link_libraries(test_report_browser PRIVATE nlohmann_json::nlohmann_json GTest::gtest
                                                    GTest::gtest_main)
  target_compile_definitions(test_report_browser PRIVATE INVD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                         INVD_BINARY_DIR="${PROJECT_BINARY_DIR}")
  add_dependencies(test_report_browser invdrive)
  gtest_discover_tests(test_report_browser DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 RUN_SERIAL
                       TRUE SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endif()
