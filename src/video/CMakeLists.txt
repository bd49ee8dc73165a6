# Video output: PNG sequences (stb_image_write, worker threads) and H.264 MP4 (FFmpeg, on a
# thread of its own beside the drawing).
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

add_library(buoysim_video STATIC
  mp4_encoder.cpp
  mp4_encoder_thread.cpp
  png_sequence_writer.cpp
)
target_include_directories(buoysim_video PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(buoysim_video PUBLIC fmt::fmt Threads::Threads buoysim_io
                      PRIVATE PkgConfig::FFMPEG PkgConfig::STB buoysim_options)
