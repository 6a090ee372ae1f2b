# atc_view: the live and replay view in a browser (tools/view/README.md).
# The page's files are copied beside the program (build/tools/view/web/) and
# installed with it (share/atc-doda/view/, beside the data of deploy/install.cmake); nothing is fetched at run time.
add_library(atc_view_parts STATIC protocol.cc conflicts.cc static_files.cc listen_address.cc view_server.cc
            replay_run.cc replay_channel.cc live_feed.cc)
target_link_libraries(atc_view_parts PUBLIC atc_wire atc_airspace atc_root_include Boost::headers Threads::Threads
                      PRIVATE nlohmann_json::nlohmann_json atc_warnings)

add_executable(atc_view main.cc)
target_link_libraries(atc_view PRIVATE atc_view_parts atc_supervisor atc_cli atc_warnings)

set(ATC_VIEW_WEB index.html view.js view.css)
foreach(_f IN LISTS ATC_VIEW_WEB)
  configure_file(web/${_f} ${CMAKE_CURRENT_BINARY_DIR}/web/${_f} COPYONLY)
endforeach()
install(TARGETS atc_view RUNTIME DESTINATION bin)
install(DIRECTORY web/ DESTINATION share/atc-doda/view)

# The viewer's cost beside a 200-aircraft run with 10 clients (deploy/bench.sh view).
add_executable(atc_view_bench bench/view_bench.cc)
target_link_libraries(atc_view_bench PRIVATE atc_supervisor nlohmann_json::nlohmann_json CLI11::CLI11 Boost::headers
                      Threads::Threads atc_warnings)
