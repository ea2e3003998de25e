# RAPs as programs of their own over the RAP protocol (interfaces/rap-protocol.md): the example
# brigade on the C++ client library (interfaces/clients/cpp, built with interfaces/); brigade.py
# and chief.py use the Python client (interfaces/clients/python).
add_executable(remote_rap_brigade brigade.cpp)
target_link_libraries(remote_rap_brigade PRIVATE rapteam::rap_client)
rapteam_set_compile_options(remote_rap_brigade)
