# The Debian package of a target build (cpack in build/<preset>/): socnav_fw, socnav_ctl, the
# shipped configurations in /etc/socnav (kept across upgrades) and the systemd unit. One package
# per target: amd64 (x86-64 PC), arm64 (Jetson), armhf (Jetson TK1).
install(TARGETS socnav_fw socnav_ctl RUNTIME DESTINATION bin)
install(FILES ${PROJECT_SOURCE_DIR}/firmware/config/robot.yaml
              ${PROJECT_SOURCE_DIR}/firmware/config/sim.yaml
        DESTINATION /etc/socnav)
install(FILES ${PROJECT_SOURCE_DIR}/firmware/config/socnav.service DESTINATION /lib/systemd/system)

if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64)$")
  set(socnav_deb_arch arm64)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^arm")
  set(socnav_deb_arch armhf)
else()
  set(socnav_deb_arch amd64)
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME socnav)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Social-navigation controller firmware for a mobile service robot")
set(CPACK_PACKAGE_CONTACT "socnav maintainers <socnav@localhost>")
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE ${socnav_deb_arch})
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
# The libraries the programs link (yaml-cpp from Debian 12); set by hand, as dpkg-shlibdeps cannot
# read cross-built binaries.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libc6 (>= 2.34), libstdc++6 (>= 12), libyaml-cpp0.7")
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
# /etc/socnav's files are the robot's own once edited: dpkg keeps them on upgrade.
file(WRITE ${PROJECT_BINARY_DIR}/debian/conffiles "/etc/socnav/robot.yaml\n/etc/socnav/sim.yaml\n")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${PROJECT_BINARY_DIR}/debian/conffiles)
set(CPACK_WARN_ON_ABSOLUTE_INSTALL_DESTINATION OFF)
include(CPack)
