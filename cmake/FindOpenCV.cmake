# Finds OpenCV from Debian's per-module packages (libopencv-core-dev, libopencv-imgproc-dev, ...).
#
# Debian ships OpenCVConfig.cmake only in libopencv-dev, which pulls in every module (contrib,
# dnn, viz, ...). This module is used only when no OpenCVConfig.cmake is found, so a full
# OpenCV install, or one named by OpenCV_DIR, still wins.
#
#   find_package(OpenCV REQUIRED COMPONENTS core imgproc ...)
#
# gives the imported targets opencv_<component>, OpenCV_LIBS and OpenCV_INCLUDE_DIRS.
find_package(OpenCV QUIET CONFIG)
if(OpenCV_FOUND)
  return()
endif()

find_path(OpenCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4)
set(OpenCV_INCLUDE_DIRS ${OpenCV_INCLUDE_DIR})
set(OpenCV_LIBS)
set(_opencv_missing)
foreach(_component IN LISTS OpenCV_FIND_COMPONENTS)
  find_library(OpenCV_${_component}_LIBRARY NAMES opencv_${_component})
  if(OpenCV_${_component}_LIBRARY AND EXISTS "${OpenCV_INCLUDE_DIR}/opencv2/${_component}.hpp")
    if(NOT TARGET opencv_${_component})
      add_library(opencv_${_component} SHARED IMPORTED)
      set_target_properties(opencv_${_component} PROPERTIES
        IMPORTED_LOCATION "${OpenCV_${_component}_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${OpenCV_INCLUDE_DIR}")
    endif()
    list(APPEND OpenCV_LIBS opencv_${_component})
    set(OpenCV_${_component}_FOUND TRUE)
  else()
    list(APPEND _opencv_missing ${_component})
  endif()
endforeach()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(OpenCV
  REQUIRED_VARS OpenCV_INCLUDE_DIR OpenCV_LIBS
  HANDLE_COMPONENTS
  REASON_FAILURE_MESSAGE "missing modules: ${_opencv_missing} (Debian: libopencv-<module>-dev)")
