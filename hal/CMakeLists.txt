add_library(teleop_hal INTERFACE)
target_link_libraries(teleop_hal INTERFACE teleop_firmware)

# libsodium: the operator link's HMAC-SHA-256 and random nonces (hal/linux/sodium_hmac.hpp,
# random.hpp). Linux builds only (the aarch64 one finds Debian's libsodium-dev:arm64 through
# the toolchain's multiarch paths); the firmware itself has no crypto code
# (protocol::MessageAuthenticator is supplied by the platform).
if(NOT TELEOP_BARE_METAL)
  find_library(SODIUM_LIBRARY sodium REQUIRED)
  find_path(SODIUM_INCLUDE_DIR sodium.h REQUIRED)
  target_include_directories(teleop_hal SYSTEM INTERFACE ${SODIUM_INCLUDE_DIR})
  target_link_libraries(teleop_hal INTERFACE ${SODIUM_LIBRARY})
endif()
