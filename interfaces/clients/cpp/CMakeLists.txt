# rapteam_rap_client: the C++ client library of the RAP protocol (interfaces/rap-protocol.md), for
# RAPs written in C++ as programs of their own. Boost.Asio and nlohmann-json only.
add_library(rapteam_rap_client STATIC src/client.cpp)
add_library(rapteam::rap_client ALIAS rapteam_rap_client)
target_include_directories(rapteam_rap_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rapteam_rap_client PUBLIC Boost::headers nlohmann_json::nlohmann_json
                                                Threads::Threads)
rapteam_set_compile_options(rapteam_rap_client)
