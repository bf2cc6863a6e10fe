# place_generated.cmake — run with cmake -P after fastddsgen: copies FLAT_DIR/<Name>{.h,.cxx,
# PubSubTypes.h,PubSubTypes.cxx} to OUT_DIR/<pkg>/msg/ for each pkg/msg/Name in MSGS (a |-separated list).
string(REPLACE "|" ";" MSGS "${MSGS}")
foreach(msg ${MSGS})
  get_filename_component(stem ${msg} NAME)
  get_filename_component(dir ${msg} DIRECTORY)
  file(MAKE_DIRECTORY ${OUT_DIR}/${dir})
  foreach(suffix .h .cxx PubSubTypes.h PubSubTypes.cxx)
    if(NOT EXISTS ${FLAT_DIR}/${stem}${suffix})
      message(FATAL_ERROR "fastddsgen did not generate ${stem}${suffix} (see its output above)")
    endif()
    file(COPY_FILE ${FLAT_DIR}/${stem}${suffix} ${OUT_DIR}/${msg}${suffix})
  endforeach()
endforeach()
