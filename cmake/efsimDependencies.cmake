# The third-party packages the efsim libraries link, found the same way by the
# build tree and by efsimConfig.cmake (all Debian 12 packages, tools/setup).
# The libraries are static, so a consumer links their private dependencies
# too: each one is found here, and an imported target stands for it.
include(CMakeFindDependencyMacro)
# From efsimConfig.cmake a missing dependency makes find_package(efsim) fail
# with its name (find_dependency); in efsim's own build it is a hard error.
macro(efsim_find_dependency)
  if(CMAKE_FIND_PACKAGE_NAME STREQUAL "efsim")
    find_dependency(${ARGV})
  else()
    find_package(${ARGV} REQUIRED)
  endif()
endmacro()

# Bullet in module mode: Debian's BulletConfig.cmake has broken include paths.
# efsim::bullet wraps FindBullet's variables (efsim_sim links it privately:
# Bullet types stay in sim/*.cpp).
efsim_find_dependency(Bullet MODULE)
if(NOT TARGET efsim::bullet)
  add_library(efsim::bullet INTERFACE IMPORTED)
  target_include_directories(efsim::bullet SYSTEM INTERFACE ${BULLET_INCLUDE_DIRS})
  target_link_libraries(efsim::bullet INTERFACE ${BULLET_LIBRARIES})
endif()
efsim_find_dependency(tinyxml2 CONFIG)
efsim_find_dependency(PNG)
efsim_find_dependency(Freetype)   # render/text.cpp
efsim_find_dependency(nlohmann_json CONFIG)
efsim_find_dependency(OpenMP)
efsim_find_dependency(PkgConfig)
# OSMesa only: linking libGL beside it makes glGetString return NULL.
if(NOT TARGET PkgConfig::OSMESA)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
endif()
# Video (render/video.cpp): FFmpeg's encoding libraries.
if(NOT TARGET PkgConfig::FFMPEG)
  pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
endif()
# Vector figures (render/figure.cpp): SVG, PDF and PNG through cairo.
if(NOT TARGET PkgConfig::CAIRO)
  pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
endif()
