# ---- clients: the reference device client of the live bridge (docs/live_protocol.md) and the
# deadline floor. Outside the layers' chain: it links only the wire format (live/live_protocol.cpp,
# compiled in here) and Eigen, not the simulator. ----
add_library(tov_client STATIC
  simulated_device.cpp
  scripted_participant.cpp
  udp_client.cpp
  ${PROJECT_SOURCE_DIR}/live/live_protocol.cpp
)
target_include_directories(tov_client PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tov_client PUBLIC Eigen3::Eigen)

add_executable(tovsim-client main.cpp)
target_link_libraries(tovsim-client PRIVATE tov_client CLI11::CLI11)

# A CHAI3D device (--backend chai3d): only where CHAI3D is installed (docs/chai3d_devices.md).
option(TOV_CHAI3D "Build tovsim-client's CHAI3D backend (-DCHAI3D_DIR=<CHAI3D's build or install dir>)" OFF)
if(TOV_CHAI3D)
  find_package(CHAI3D CONFIG NAMES CHAI3D chai3d)
  if(CHAI3D_FOUND)
    target_sources(tovsim-client PRIVATE chai3d_device.cpp)
    target_compile_definitions(tovsim-client PRIVATE TOV_HAVE_CHAI3D ${CHAI3D_DEFINITIONS})
    target_include_directories(tovsim-client PRIVATE ${CHAI3D_INCLUDE_DIRS})
    target_link_directories(tovsim-client PRIVATE ${CHAI3D_LIBRARY_DIRS})
    target_link_libraries(tovsim-client PRIVATE ${CHAI3D_LIBRARIES})
  else()
    message(WARNING "TOV_CHAI3D=ON but CHAI3D was not found (set CHAI3D_DIR): --backend chai3d will say so")
  endif()
endif()

include(GNUInstallDirs)
install(TARGETS tovsim-client RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The bare 1 kHz loop on the session's clock (header-only): the standard library and threads only.
find_package(Threads REQUIRED)
add_executable(tovsim-deadline-floor deadline_floor.cpp)
target_include_directories(tovsim-deadline-floor PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(tovsim-deadline-floor PRIVATE Threads::Threads)
