find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)

# The `semiwave` CLI: one file per subcommand (cmd_*.cpp), each registering itself.
file(GLOB cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/semiwave/*.cpp")
add_executable(semiwave ${cli_sources})
target_link_libraries(semiwave PRIVATE semiwave_encoder semiwave_common CLI11::CLI11 nlohmann_json::nlohmann_json)
if(TARGET semiwave_decoder)
  target_link_libraries(semiwave PRIVATE semiwave_decoder)
endif()
target_include_directories(semiwave PRIVATE ${PROJECT_SOURCE_DIR})
semiwave_warnings(semiwave)
