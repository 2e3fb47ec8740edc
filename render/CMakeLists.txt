# invd_render: camera views (OSMesa, loaded at run time), BEV canvas and rollout video (OpenCV).
find_path(OSMESA_INCLUDE GL/osmesa.h REQUIRED)
find_library(OSMESA_LIB OSMesa)  # only its path is used: the library is dlopen'ed when needed
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)

invd_library(invd_render
  SOURCES gl_api.cpp gl_context.cpp mesh.cpp static_scene.cpp dynamic_scene.cpp
          scene_renderer.cpp bev_canvas.cpp video_writer.cpp memory.cpp path_thumbnail.cpp
  DEPS invd_world opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio ${CMAKE_DL_LIBS})
target_include_directories(invd_render PRIVATE ${OSMESA_INCLUDE})
target_include_directories(invd_render SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
if(OSMESA_LIB)
  get_filename_component(OSMESA_REAL ${OSMESA_LIB} REALPATH)
else()
  set(OSMESA_REAL "")
endif()
set_source_files_properties(gl_api.cpp PROPERTIES
  COMPILE_DEFINITIONS "INVD_OSMESA_LIBRARY=\"${OSMESA_REAL}\"")
