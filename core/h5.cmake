# trackdyn_h5: the HDF5 writer and reader helpers (docs/outputs.md). Included from core/CMakeLists.txt.
add_library(trackdyn_h5
  src/h5_writer.cpp
)
target_include_directories(trackdyn_h5 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# HDF5::HDF5 carries both the C and the C++ libraries (hdf5::hdf5_cpp alone misses the C one); the public header
# includes <H5Ipublic.h> for hid_t and hsize_t, so the dependency is public.
# Dimension scales (H5DS) are in the high-level library (Debian: libhdf5_serial_hl, from libhdf5-dev), which
# FindHDF5's HL component gives as HDF5_HL_LIBRARIES; the public header needs none of it.
target_link_libraries(trackdyn_h5 PUBLIC trackdyn_base HDF5::HDF5 PRIVATE ${HDF5_HL_LIBRARIES} trackdyn_warnings)
