# Unit tests: no GL context. Each room of the code that has unit tests has its own folder here
# (the image metrics are tested in core/); a folder listed here must exist.
foreach(room core io reference)
  add_subdirectory(${room})
endforeach()
