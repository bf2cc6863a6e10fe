# Run at install time (install(CODE ...) in CMakeLists.txt): copies the systemd units and asymov.env,
# whose paths are written for /usr/local, with /usr/local replaced by the prefix being installed to
# (so a .deb, installed under /usr, starts /usr/bin/asymov-coordinator). Inputs: ASYMOV_SYSTEMD_DIR.
set(_dest "$ENV{DESTDIR}${CMAKE_INSTALL_PREFIX}")
foreach(_file asymov-coordinator.service asymov-roadmap-worker@.service asymov-task-worker.service
              asymov.target asymov.env)
  file(READ "${ASYMOV_SYSTEMD_DIR}/${_file}" _text)
  string(REPLACE "/usr/local" "${CMAKE_INSTALL_PREFIX}" _text "${_text}")
  if(_file STREQUAL "asymov.env")
    set(_dir "${_dest}/share/asymov/systemd")
  else()
    set(_dir "${_dest}/lib/systemd/system")
  endif()
  file(MAKE_DIRECTORY "${_dir}")
  file(WRITE "${_dir}/${_file}" "${_text}")
  message(STATUS "Installing: ${_dir}/${_file}")
endforeach()
# The units' service user (systemd-sysusers reads /usr/lib/sysusers.d; install.sh and the .deb's
# postinst create it).
file(MAKE_DIRECTORY "${_dest}/lib/sysusers.d")
file(COPY_FILE "${ASYMOV_SYSTEMD_DIR}/asymov.sysusers" "${_dest}/lib/sysusers.d/asymov.conf")
message(STATUS "Installing: ${_dest}/lib/sysusers.d/asymov.conf")
