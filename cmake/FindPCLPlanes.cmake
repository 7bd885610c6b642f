# FindPCLPlanes: the parts of PCL (Debian: libpcl-dev, 1.13) that plane segmentation needs,
# found directly. PCL's own CMake config always looks for VTK (and through it MPI and Qt), which
# these modules do not use; its libraries load without them.
# Defines PCLPlanes_FOUND and PCL::planes (headers and the common, features, segmentation,
# search, kdtree, octree, sample_consensus and filters libraries).
find_path(PCLPlanes_INCLUDE_DIR NAMES pcl/point_types.h PATH_SUFFIXES pcl-1.13)
set(_pcl_libs)
foreach(_m common features segmentation search kdtree octree sample_consensus filters)
  find_library(PCLPlanes_${_m}_LIBRARY NAMES pcl_${_m})
  mark_as_advanced(PCLPlanes_${_m}_LIBRARY)
  list(APPEND _pcl_libs ${PCLPlanes_${_m}_LIBRARY})
  list(APPEND _pcl_vars PCLPlanes_${_m}_LIBRARY)
endforeach()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(PCLPlanes REQUIRED_VARS PCLPlanes_INCLUDE_DIR ${_pcl_vars})
if(PCLPlanes_FOUND AND NOT TARGET PCL::planes)
  add_library(PCL::planes INTERFACE IMPORTED)
  set_target_properties(PCL::planes PROPERTIES
                        INTERFACE_INCLUDE_DIRECTORIES "${PCLPlanes_INCLUDE_DIR}"
                        INTERFACE_LINK_LIBRARIES "${_pcl_libs}")
endif()
mark_as_advanced(PCLPlanes_INCLUDE_DIR)
