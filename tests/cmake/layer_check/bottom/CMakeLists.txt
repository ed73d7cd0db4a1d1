add_library(boomerang_bottom INTERFACE)
if(BREAK)
  target_link_libraries(boomerang_bottom INTERFACE $<LINK_ONLY:boomerang_top>)
endif()
