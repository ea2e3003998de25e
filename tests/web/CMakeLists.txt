# Tests of the web layer and the pages (issue 15): the server's sign-in, the voting page's load
# test (1,000 WebSocket voters, gtest), and the pages in headless Chromium (browser_tests.py,
# through chromedriver; skipped when Chromium is not installed).
rapteam_add_test(web_test SOURCES server_test.cpp
  LIBS rapteam::web Boost::headers Threads::Threads)
rapteam_add_test(web_team_view_test SOURCES team_view_test.cpp
  LIBS rapteam::web rapteam::testing nlohmann_json::nlohmann_json)
if(RAPTEAM_WITH_SDV)
  rapteam_add_test(web_vote_load_test SOURCES vote_load_test.cpp
    LIBS rapteam_sdv_cli Boost::headers Threads::Threads nlohmann_json::nlohmann_json)
endif()

find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND AND RAPTEAM_WITH_SDV AND RAPTEAM_WITH_RESCUE)
  foreach(test IN ITEMS chief_assigns chief_task_taken_back_at_timeout chief_refuses_bad_input
                        chief_roster_token_signs_in chief_map_shows_camera_frame
                        proxy_serves_its_team_view proxy_team_view_of_each_proxy
                        crowd_proxy_serves_its_voting_page
                        sign_in_refused team_view_shows_plans_and_holders
                        vote_votel_reaches_another_page)
    add_test(NAME web.browser.${test}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_tests.py
                     --rapteam $<TARGET_FILE:rapteam> ${test})
    set_tests_properties(web.browser.${test} PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77)
  endforeach()
endif()
