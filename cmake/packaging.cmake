# The install layout and the Debian package (deploy/package.sh runs
# `cpack -G DEB`). Configured with CMAKE_INSTALL_PREFIX=/usr this is the
# package's layout (the default here):
#   /usr/bin                 the programs (services/CMakeLists.txt)
#   /etc/servo               every config file, as conffiles; servo.env chooses
#                            the system and the experiment the units run
#   /usr/share/servo         the IDL and the DDS profile
#   /lib/systemd/system      the units and servo.target (servo-can0.service: can0 up
#                            at the drive's bitrate, installed, not enabled)
#   /lib/udev/rules.d        /dev/cpu_dma_latency to the servo group
#   /usr/share/servo/network can0 for systemd-networkd (copied to /etc by the admin)
#   /usr/lib/sysusers.d      the servo user
# The config files name one another by relative paths, so they keep their
# tree; only the DDS profile lives apart, and the installed system files
# name it by its absolute path. The units assume the package's paths: they
# are installed only with the /usr prefix.
# The package's layout is the default; --prefix at install time still works
# for the programs and configs.
if(CMAKE_INSTALL_PREFIX_INITIALIZED_TO_DEFAULT)
  set(CMAKE_INSTALL_PREFIX /usr CACHE PATH "Install prefix (/usr: the Debian package's layout)" FORCE)
endif()
include(GNUInstallDirs)

set(SERVO_INSTALL_SYSCONFDIR ${CMAKE_INSTALL_FULL_SYSCONFDIR}/servo)
set(SERVO_INSTALL_DDS_PROFILE ${CMAKE_INSTALL_FULL_DATADIR}/servo/dds/loopback_profile.xml)
set(servo_packaging_dir ${CMAKE_BINARY_DIR}/packaging)

# Configs: the tree as it is, except config/dds (installed to share/servo by
# common/dds) and the system files, rewritten to name the installed profile.
install(DIRECTORY ${SERVO_CONFIG_DIR}/ DESTINATION ${SERVO_INSTALL_SYSCONFDIR}
        PATTERN dds EXCLUDE PATTERN system EXCLUDE)
file(GLOB servo_system_files CONFIGURE_DEPENDS ${SERVO_CONFIG_DIR}/system/*.yaml)
set(servo_conffiles)
foreach(system_file IN LISTS servo_system_files)
  get_filename_component(name ${system_file} NAME)
  file(READ ${system_file} text)
  string(REGEX REPLACE "(\n|^)dds_profile:[^\n]*" "\\1dds_profile: ${SERVO_INSTALL_DDS_PROFILE}"
                       text "${text}")
  file(GENERATE OUTPUT ${servo_packaging_dir}/system/${name} CONTENT "${text}")
  install(FILES ${servo_packaging_dir}/system/${name}
          DESTINATION ${SERVO_INSTALL_SYSCONFDIR}/system)
endforeach()
install(FILES ${SERVO_SOURCE_DIR}/deploy/systemd/servo.env DESTINATION ${SERVO_INSTALL_SYSCONFDIR})

file(GLOB servo_idl_sources CONFIGURE_DEPENDS ${SERVO_SOURCE_DIR}/idl/*.idl)
install(FILES ${servo_idl_sources} DESTINATION ${CMAKE_INSTALL_DATADIR}/servo/idl)
install(FILES ${SERVO_SOURCE_DIR}/deploy/foxglove/servo.json
        DESTINATION ${CMAKE_INSTALL_DATADIR}/servo/foxglove)
install(FILES ${SERVO_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
# The README's links (docs/NAME.md) resolve beside it; the units' Documentation= name these.
install(DIRECTORY ${SERVO_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)
# Not in /lib/systemd/network: systemd-networkd would apply it wherever it runs.
install(FILES ${SERVO_SOURCE_DIR}/deploy/network/80-servo-can0.network
        DESTINATION ${CMAKE_INSTALL_DATADIR}/servo/network)

# Units of the programs this tree builds (servo-node and servo-can-bridge
# join when their targets exist).
set(servo_units servo.target servo-processes.target servo-rig-sim.service servo-observer.service
    servo-controller@.service servo-supervisor.service servo-recorder.service servo-can0.service
    servo-foxglove.service)
foreach(program servo-node servo-can-bridge)
  if(TARGET ${program})
    list(APPEND servo_units ${program}.service)
  endif()
endforeach()
list(TRANSFORM servo_units PREPEND ${SERVO_SOURCE_DIR}/deploy/systemd/ OUTPUT_VARIABLE servo_unit_files)
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  install(FILES ${servo_unit_files} DESTINATION /lib/systemd/system)
  install(FILES ${SERVO_SOURCE_DIR}/deploy/systemd/servo.sysusers
          DESTINATION lib/sysusers.d RENAME servo.conf)
  install(FILES ${SERVO_SOURCE_DIR}/deploy/systemd/60-servo-cpu-dma-latency.rules
          DESTINATION /lib/udev/rules.d)
else()
  message(STATUS "servo: systemd units are installed only with CMAKE_INSTALL_PREFIX=/usr "
                 "(the Debian package's layout; deploy/package.sh)")
endif()

# dpkg: every file under /etc/servo is a conffile (an admin's edit survives
# an upgrade and a remove).
file(GLOB_RECURSE servo_config_sources CONFIGURE_DEPENDS RELATIVE ${SERVO_CONFIG_DIR}
     ${SERVO_CONFIG_DIR}/*)
list(FILTER servo_config_sources EXCLUDE REGEX "^dds/")
list(APPEND servo_config_sources servo.env)
list(SORT servo_config_sources)
list(TRANSFORM servo_config_sources PREPEND ${SERVO_INSTALL_SYSCONFDIR}/)
list(JOIN servo_config_sources "\n" servo_conffiles_text)
file(WRITE ${servo_packaging_dir}/conffiles "${servo_conffiles_text}\n")

# Only the product's programs go in the package (bench/ installs its tools
# for developers' own installs).
set(SERVO_PACKAGE_PROGRAMS servo-experiment servo-launch servo-rig-sim servo-observer
    servo-controller servo-supervisor servo-recorder servoctl servo-plot servo-node
    servo-can-bridge servo-can-drive-sim servo-can servo-foxglove)
configure_file(${SERVO_SOURCE_DIR}/cmake/package_programs_only.cmake.in
               ${servo_packaging_dir}/package_programs_only.cmake @ONLY)
# What the package needs built (deploy/package.sh): the programs, not the
# tests and benchmarks; so installing does not first build `all`.
add_custom_target(servo_package_programs)
# bench_trace has an install rule of its own (bench/): built so that the
# staging install finds it, then left out by package_programs_only.
foreach(program IN LISTS SERVO_PACKAGE_PROGRAMS ITEMS bench_trace)
  if(TARGET ${program})
    add_dependencies(servo_package_programs ${program})
  endif()
endforeach()
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME servo)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "servo maintainers <servo@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Servo control system: rig, observer, controllers, supervisor and recorder over Fast DDS")
set(CPACK_PACKAGING_INSTALL_PREFIX ${CMAKE_INSTALL_PREFIX})
# Absolute destinations (/etc/servo, /lib/systemd/system) land in the staging tree.
set(CPACK_SET_DESTDIR ON)
set(CPACK_PRE_BUILD_SCRIPTS ${servo_packaging_dir}/package_programs_only.cmake)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# systemd-sysusers (postinst), userdel (postrm).
set(CPACK_DEBIAN_PACKAGE_DEPENDS "systemd, passwd")
# ip (servo-can0.service), udevadm (postinst applies the udev rule), gnuplot (servo-plot and
# servo-launch --plots draw with it).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "iproute2, udev, gnuplot-nox | gnuplot")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    ${servo_packaging_dir}/conffiles ${SERVO_SOURCE_DIR}/deploy/debian/postinst
    ${SERVO_SOURCE_DIR}/deploy/debian/prerm ${SERVO_SOURCE_DIR}/deploy/debian/postrm)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
include(CPack)
