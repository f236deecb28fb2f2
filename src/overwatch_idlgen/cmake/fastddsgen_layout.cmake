# cmake -P fastddsgen_layout.cmake -DFLAT_DIR=<dir> -DOUT_DIR=<dir> -DIDL_RELS=<a/msg/X.idl;...>
# fastddsgen writes every output (and those of included files) flat into one directory, while
# the generated headers include each other as "<pkg>/msg/<Name>.h". This copies each IDL's own
# outputs from FLAT_DIR into OUT_DIR/<pkg>/msg/, only when their content changed.
foreach(rel IN LISTS IDL_RELS)
  get_filename_component(dir "${rel}" DIRECTORY)
  get_filename_component(name "${rel}" NAME_WE)
  file(GLOB outputs "${FLAT_DIR}/${name}.h" "${FLAT_DIR}/${name}.cxx"
                    "${FLAT_DIR}/${name}PubSubTypes.h" "${FLAT_DIR}/${name}PubSubTypes.cxx")
  if(NOT outputs)
    message(FATAL_ERROR "fastddsgen produced nothing for ${rel} in ${FLAT_DIR}")
  endif()
  file(MAKE_DIRECTORY "${OUT_DIR}/${dir}")
  foreach(out IN LISTS outputs)
    get_filename_component(base "${out}" NAME)
    file(COPY_FILE "${out}" "${OUT_DIR}/${dir}/${base}" ONLY_IF_DIFFERENT)
  endforeach()
endforeach()
