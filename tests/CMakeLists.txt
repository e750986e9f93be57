include(GoogleTest)
# One test program per library; each folder lists its own sources.
add_subdirectory(dem)
add_subdirectory(analysis)
add_subdirectory(plot)
add_subdirectory(calibrate)
add_subdirectory(inverse)
add_subdirectory(continuum)
