# ASan + UBSan for the sanitizer preset; every UB report is fatal so ctest sees it.
if(TELEOP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
