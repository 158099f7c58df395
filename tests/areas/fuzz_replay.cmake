# ---- fuzz targets, replayed over their corpus ----------------------------------
add_subdirectory(fuzz)
