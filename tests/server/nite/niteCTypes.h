/*
 * NiTE2's C types (NiteCTypes.h, NiteCEnums.h) as the binding in server/nite2 believes they
 * are laid out on x86-64: the same table as server/nite2/niteStructs.ts. The static_asserts
 * pin every size and offset the binding reads, so a change here that breaks the layout does
 * not compile. Used by mockNite2.c.
 */
#ifndef HOTEN_MOCK_NITE_CTYPES_H
#define HOTEN_MOCK_NITE_CTYPES_H

#include <assert.h>
#include <stddef.h>
#include <stdint.h>

typedef short NiteUserId;
typedef enum { NITE_STATUS_OK = 0, NITE_STATUS_ERROR = 1, NITE_STATUS_BAD_USER_ID = 2, NITE_STATUS_OUT_OF_FLOW = 3 } NiteStatus;
enum { NITE_SKELETON_NONE = 0, NITE_SKELETON_CALIBRATING = 1, NITE_SKELETON_TRACKED = 2 };
enum { NITE_USER_STATE_VISIBLE = 1, NITE_USER_STATE_NEW = 2, NITE_USER_STATE_LOST = 4 };
#define NITE_JOINT_COUNT 15

typedef struct { float x, y, z; } NitePoint3f;
typedef struct { float x, y, z, w; } NiteQuaternion;
typedef struct {
  int jointType;
  NitePoint3f position;
  float positionConfidence;
  NiteQuaternion orientation;
  float orientationConfidence;
} NiteSkeletonJoint;
typedef struct { NitePoint3f min, max; } NiteBoundingBox;
typedef struct { int type; int state; } NitePoseData;
typedef struct {
  NiteSkeletonJoint joints[NITE_JOINT_COUNT];
  int state;
} NiteSkeleton;

/* NiTE 2.2 public header. */
typedef struct {
  NiteUserId id;
  NiteBoundingBox boundingBox;
  NitePoint3f centerOfMass;
  int state;
  NiteSkeleton skeleton;
  NitePoseData poses[2];
} NiteUserData;

/* NiTE 2.3 headers (the PyPI bindings): one more int after the skeleton state. */
typedef struct {
  NiteUserId id;
  NiteBoundingBox boundingBox;
  NitePoint3f centerOfMass;
  int state;
  NiteSkeleton skeleton;
  int extra;
  NitePoseData poses[2];
} NiteUserData23;

typedef struct { NiteUserId *pixels; int width; int height; int stride; } NiteUserMap;
typedef struct { NitePoint3f point; NitePoint3f normal; } NitePlane;
typedef struct {
  int userCount;
  NiteUserData *pUser;
  NiteUserMap userMap;
  void *pDepthFrame;
  uint64_t timestamp;
  int frameIndex;
  float floorConfidence;
  NitePlane floor;
} NiteUserTrackerFrame;

static_assert(sizeof(NitePoint3f) == 12, "NitePoint3f is 12 bytes");
static_assert(sizeof(NiteQuaternion) == 16, "NiteQuaternion is 16 bytes");
static_assert(sizeof(NiteSkeletonJoint) == 40, "NiteSkeletonJoint is 40 bytes");
static_assert(offsetof(NiteSkeletonJoint, position) == 4, "joint position @4");
static_assert(offsetof(NiteSkeletonJoint, positionConfidence) == 16, "joint positionConfidence @16");
static_assert(offsetof(NiteSkeletonJoint, orientation) == 20, "joint orientation @20");
static_assert(offsetof(NiteSkeletonJoint, orientationConfidence) == 36, "joint orientationConfidence @36");
static_assert(sizeof(NiteSkeleton) == 604, "NiteSkeleton is 604 bytes");
static_assert(offsetof(NiteSkeleton, state) == 600, "skeleton state @600");
static_assert(sizeof(NiteUserData) == 664, "NiteUserData (2.2) is 664 bytes");
static_assert(offsetof(NiteUserData, boundingBox) == 4, "user boundingBox @4");
static_assert(offsetof(NiteUserData, centerOfMass) == 28, "user centerOfMass @28");
static_assert(offsetof(NiteUserData, state) == 40, "user state @40");
static_assert(offsetof(NiteUserData, skeleton) == 44, "user skeleton @44");
static_assert(offsetof(NiteUserData, poses) == 648, "user poses @648");
static_assert(sizeof(NiteUserData23) == 668, "NiteUserData (2.3) is 668 bytes");
static_assert(offsetof(NiteUserData23, skeleton) == 44, "2.3 user skeleton @44");
static_assert(sizeof(NiteUserTrackerFrame) == 88, "NiteUserTrackerFrame is 88 bytes");
static_assert(offsetof(NiteUserTrackerFrame, pUser) == 8, "frame pUser @8");
static_assert(offsetof(NiteUserTrackerFrame, userMap) == 16, "frame userMap @16");
static_assert(offsetof(NiteUserTrackerFrame, pDepthFrame) == 40, "frame pDepthFrame @40");
static_assert(offsetof(NiteUserTrackerFrame, timestamp) == 48, "frame timestamp @48");
static_assert(offsetof(NiteUserTrackerFrame, frameIndex) == 56, "frame frameIndex @56");
static_assert(offsetof(NiteUserTrackerFrame, floorConfidence) == 60, "frame floorConfidence @60");
static_assert(offsetof(NiteUserTrackerFrame, floor) == 64, "frame floor @64");

#endif
