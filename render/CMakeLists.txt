# efsim_render: OSMesa offscreen snapshots, images/PNG, FreeType text, MP4 video (FFmpeg), cameras,
# cairo figures (SVG/PDF/PNG), SVG plots and policy maps. Depends on sim (snapshot types) and planner
# (policy maps). OSMesa only: linking libGL beside it makes glGetString NULL.
# A new dependency here needs its find in cmake/efsimDependencies.cmake too.
file(GLOB EFSIM_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(efsim_render STATIC ${EFSIM_RENDER_SOURCES})
efsim_library(efsim_render render)
# cairo is public: render/figure.h draws through a cairo_t* callback.
target_link_libraries(efsim_render PUBLIC efsim_sim efsim_planner PkgConfig::CAIRO
                      PRIVATE PkgConfig::OSMESA PNG::PNG Freetype::Freetype PkgConfig::FFMPEG
                              nlohmann_json::nlohmann_json)
