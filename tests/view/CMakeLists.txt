# atc_view (tools/view): its WebSocket protocol with Beast's own client, and
# the page in headless Chromium, live beside a supervisor run and replayed.
add_executable(atc_view_tests protocol_test.cc)
target_link_libraries(atc_view_tests PRIVATE atc_view_parts nlohmann_json::nlohmann_json GTest::gtest_main atc_warnings)
target_compile_definitions(atc_view_tests PRIVATE ATC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(atc_view_tests TEST_PREFIX "view." DISCOVERY_TIMEOUT 60)

# Bad options and run directories, refused before anything starts.
add_test(NAME view.bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_test.sh ${PROJECT_BINARY_DIR})

# Chromium (Debian's chromium, installed by deploy/test.sh); skipped (77) without it.
foreach(_t live_chromium replay_chromium)
  add_test(NAME view.${_t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${_t}_test.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(view.${_t} PROPERTIES TIMEOUT 240 LABELS runtime SKIP_RETURN_CODE 77)
endforeach()

# A secure run's live view: the viewer's read-only identity hears it, a plain one does not.
add_test(NAME view.live_secure COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/live_secure_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(view.live_secure PROPERTIES TIMEOUT 240 LABELS runtime)
