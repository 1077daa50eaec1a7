add_library(kin_tools_common STATIC common/cli.cpp)
target_include_directories(kin_tools_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kin_tools_common PUBLIC kin::kin CLI11::CLI11)
kin_set_warnings(kin_tools_common)

# One executable per tool: tools/kin-<verb>.cpp.
function(kin_tool name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE kin_tools_common kin::formats ${ARGN})
  kin_set_warnings(${name})
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

kin_tool(kin-info)
kin_tool(kin-convert)
