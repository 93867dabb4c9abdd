# Hardware abstraction: CAN buses, clocks and boards. Depends on the core's
# frame type and interfaces; nothing in firmware/ depends on it.

# The allocation-free in-memory bus and manual clock: header-only,
# freestanding, for every build (the host's tests and the target images).
# Its headers are included as "hal/...".
add_library(kingpin_hal_static INTERFACE)
kingpin_facade(kingpin_hal_static INTERFACE hal ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kingpin_hal_static INTERFACE kingpin_core_headers)

if(KINGPIN_HOST)
  # The host: SocketCAN, the tests' scripted bus, the system clocks.
  add_library(kingpin_hal STATIC
    clock.cpp
    memory_bus.cpp
    socketcan_bus.cpp
  )
  target_link_libraries(kingpin_hal PUBLIC kingpin_hal_static kingpin_core PRIVATE kingpin_warnings)
elseif(KINGPIN_MPS2)
  # QEMU's mps2-an385 board. An object library, so the startup code, the
  # vectors and the __sinit override are always linked, not picked from an
  # archive only when something happens to ask for them.
  add_library(kingpin_board_mps2_an385 OBJECT
    mps2_an385/startup.cpp
    mps2_an385/semihosting_io.cpp
    mps2_an385/instruction_clock.cpp
    mps2_an385/stack_meter.cpp
    mps2_an385/no_stdio.cpp
  )
  target_include_directories(kingpin_board_mps2_an385 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an385)
  target_compile_options(kingpin_board_mps2_an385 PRIVATE -Wall -Wextra -Wconversion -Werror)
  # newlib-nano with librdimon's semihosting system calls, our own startup
  # and memory map, and a heap guard: every allocator entry point is
  # wrapped to a symbol nobody defines, so a call to any of them from
  # anywhere in the image fails the link ("undefined reference to
  # `__wrap_malloc'"). tests/target/check_no_heap.sh proves it does.
  set(heap_entry_points malloc _malloc_r calloc _calloc_r realloc _realloc_r free _free_r
      memalign _memalign_r sbrk _sbrk _sbrk_r)
  set(heap_guard "")
  foreach(symbol ${heap_entry_points})
    list(APPEND heap_guard "-Wl,--wrap=${symbol}")
  endforeach()
  set(KINGPIN_MPS2_LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an385/mps2_an385.ld
      CACHE INTERNAL "the images' memory map (they relink when it changes)")
  target_link_options(kingpin_board_mps2_an385 INTERFACE
    -nostartfiles --specs=nano.specs --specs=rdimon.specs -T${KINGPIN_MPS2_LINKER_SCRIPT}
    ${heap_guard})
endif()
