# SOFTGL_SANITIZE: ASan + UBSan for every target; UBSan errors abort so tests fail on them.
if(SOFTGL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
