# Rooms the build enforces. A room is one folder of sources (host/sweep,
# hal, ...). Its headers are reached as "ROOM/name.hpp" through a facade: a
# directory in the build tree holding only a link named ROOM to the
# folder, so a target sees the rooms it links and no others. An include of
# a room that is not linked (one that points up the floors) is a missing
# file, and the build fails.

# kingpin_facade(TARGET SCOPE ROOM DIR): TARGET (and, with PUBLIC or
# INTERFACE, whatever links it) includes DIR's headers as "ROOM/...".
function(kingpin_facade target scope room dir)
  set(facade ${CMAKE_BINARY_DIR}/facades/${room})
  file(MAKE_DIRECTORY ${facade})
  if(NOT EXISTS ${facade}/${room})
    file(CREATE_LINK ${dir} ${facade}/${room} SYMBOLIC)
  endif()
  target_include_directories(${target} ${scope} ${facade})
endfunction()
