add_library(teleop_hal INTERFACE)
target_link_libraries(teleop_hal INTERFACE teleop_firmware)

# libsodium: the operator link's HMAC-SHA-256 and random nonces (hal/linux/sodium_hmac.hpp,
# random.hpp). Native Linux builds only: cross builds have no target libsodium, and the
# firmware itself has no crypto code (protocol::MessageAuthenticator is supplied).
if(NOT CMAKE_CROSSCOMPILING)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET GLOBAL libsodium)
  target_link_libraries(teleop_hal INTERFACE PkgConfig::SODIUM)
endif()
