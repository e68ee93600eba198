# efsim_planner: pure decision making (POMDPs, QMDP, beliefs, MODIA, learning,
# the Experience Filter, .pomdp I/O). Depends on nothing else of ours and on
# no Bullet/OSMesa type.
file(GLOB EFSIM_PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(efsim_planner STATIC ${EFSIM_PLANNER_SOURCES})
efsim_library(efsim_planner planner)
# nlohmann/json_fwd.hpp is in stop_uncontrolled.h; OpenMP only in kernel_fit.cpp.
target_link_libraries(efsim_planner PUBLIC nlohmann_json::nlohmann_json PRIVATE OpenMP::OpenMP_CXX)
