#pragma once
// The plain C interface between io/rosbag.cc and libhsm_rosbag.so (plugin/rosbag_ros.cc): the
// structs both sides fill and read. No C++ type and no exception crosses it; every function
// returns 0 on success and writes a message into the caller's err buffer otherwise.
#include <stddef.h>
#include <stdint.h>

// The interface version hsm_rosbag_version() returns; bumped when anything below changes.
#define HSM_ROSBAG_INTERFACE 2

extern "C" {

// One topic of a bag: its name, message type (e.g. "sensor_msgs/Image") and message count.
struct HsmBagTopic {
  char name[256];
  char type[128];
  long messages;
};

// A sensor_msgs/Image: the header's stamp (seconds) and the image fields. `data` points into
// the plugin's handle and stays valid until the next call on that handle.
struct HsmBagImage {
  double stamp;
  uint32_t width, height, step;
  uint8_t is_bigendian;
  char encoding[64];
  const uint8_t* data;
  size_t size;
};

// A sensor_msgs/CameraInfo: the header's stamp, the image size and the intrinsic matrix K
// (row-major 3x3: fx 0 cx / 0 fy cy / 0 0 1).
struct HsmBagCameraInfo {
  double stamp;
  uint32_t width, height;
  double k[9];
};

// One geometry_msgs/TransformStamped of a tf2_msgs/TFMessage (or tf/tfMessage: the same fields):
// the header's stamp and frame, the child frame and the transform. The strings point into the
// plugin's handle and stay valid until the next call on that handle.
struct HsmBagTransform {
  double stamp;
  const char* frame_id;
  const char* child_frame_id;
  double translation[3];  // x, y, z
  double rotation[4];     // quaternion x, y, z, w
};

}  // extern "C"
