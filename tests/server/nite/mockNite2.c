/*
 * Mock libNiTE2.so for the tests of server/nite2 (built with gcc -shared -fPIC by
 * mockNiteLibrary.ts). It exports the NiTE2 C calls the live source uses, with the real
 * x86-64 struct layouts (niteCTypes.h, checked there with static_assert), and plays a
 * deterministic sequence of frames so the binding's decoding can be checked exactly.
 *
 * It proves that the binding decodes the layout we believe NiTE2 uses; it does not prove
 * that NiTE2 uses it. Only a real libNiTE2.so with a sensor can confirm that.
 *
 * Configuration, read from the environment by niteInitialize (which also resets all state):
 *   MOCK_NITE_STRIDE=664|668|672  byte stride of the NiteUserData array: 664 is the public
 *                                 NiTE 2.2 header, 668 the NiTE 2.3 headers (one more int
 *                                 after the skeleton state), 672 a layout the binding must
 *                                 refuse. Default 664.
 *   MOCK_NITE_FRAMES=N            niteReadUserTrackerFrame fails (NITE_STATUS_ERROR) after
 *                                 N frames. Default 0: endless.
 *   MOCK_NITE_DELAY_MS=D          niteReadUserTrackerFrame blocks D ms, like a sensor at
 *                                 30 fps. Default 33.
 *   MOCK_NITE_FAIL_INIT=1         niteInitialize returns NITE_STATUS_ERROR.
 *   MOCK_NITE_FAIL_TRACKER=1      niteInitializeUserTracker returns NITE_STATUS_ERROR.
 *
 * The sequence (s = index in the sequence, 0-based; frameIndex = 100 + s; timestamp =
 * 5 000 000 + 33 333·s microseconds):
 *   user 1: in every frame. s = 0 has the NEW flag. Its skeleton is NONE until the binding
 *           calls niteStartSkeletonTracking(1); the two frames after that call report
 *           CALIBRATING, every later one TRACKED.
 *   user 3: in frames s = 4..9, second in the array (so the stride matters). s = 4 has the
 *           NEW flag, s = 9 the LOST flag (skeleton NONE); same skeleton rule as user 1.
 * Joint j of user u in frame s (all values exact in float):
 *   position    x = 100·j + s + 0.5, y = 1000 − 50·j + 10·u, z = 2000 + 10·s + 100·u (mm)
 *   confidence  (j mod 3) / 2
 *   orientation QUATERNIONS[(s + j + u) mod 4], confidence 1 if j is even, else 0.5;
 *               hands and feet (6, 7, 13, 14): (0, 0, 0, 0) with confidence 0, as NiTE2.
 *
 * Every call is recorded (mockNiteStats); a call that starts while another NiTE call is
 * still running on another thread counts as a violation, as does a bad handle or frame.
 */
#define _POSIX_C_SOURCE 200809L
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "niteCTypes.h"

/* ---- mock state ---- */

#define MAX_USERS 2
#define MAX_STRIDE 672
#define FRAME_POOL 4
#define MAX_RECORDED_IDS 8

/* Exported so the tests can read it through koffi; plain ints keep the layout obvious. */
typedef struct {
  int initializeCalls;
  int shutdownCalls;
  int trackerInitCalls;
  int trackerShutdownCalls;
  int readCalls;
  int releaseCalls;
  int outstandingFrames;
  int violations;
  int startTrackingCalls;
  int stopTrackingCalls;
  int smoothingCalls;
  int stride;
  float lastSmoothing;
  int startTrackingIds[MAX_RECORDED_IDS];
  int stopTrackingIds[MAX_RECORDED_IDS];
} MockNiteStats;

typedef struct {
  NiteUserTrackerFrame frame;
  unsigned char users[MAX_USERS * MAX_STRIDE];
  int inUse;
} PooledFrame;

static MockNiteStats stats;
static PooledFrame pool[FRAME_POOL];
static int trackerToken; /* the handle is &trackerToken while a tracker is open */
static int trackerOpen;
static int framesLimit;
static int delayMs = 33;
static int sequenceIndex;
/* Sequence index of the frame after which niteStartSkeletonTracking(u) was called, or -1. */
static int trackingRequestedAt[8];
static atomic_int callsInFlight;

static const NiteQuaternion QUATERNIONS[4] = {
  {0.0f, 0.0f, 0.0f, 1.0f},
  {0.5f, 0.5f, 0.5f, 0.5f},
  {0.5f, -0.5f, 0.5f, 0.5f},
  {0.0f, 1.0f, 0.0f, 0.0f},
};

static int envInt(const char *name, int fallback) {
  const char *value = getenv(name);
  return value != NULL && value[0] != '\0' ? atoi(value) : fallback;
}

/* Every exported NiTE call is bracketed by enter/leave: overlapping calls are a violation
 * (the binding promises to serialise its calls even though reads run on another thread). */
static void enter(void) {
  if (atomic_fetch_add(&callsInFlight, 1) != 0) stats.violations++;
}
static void leave(void) { atomic_fetch_sub(&callsInFlight, 1); }

static int hasNoOrientation(int joint) { return joint == 6 || joint == 7 || joint == 13 || joint == 14; }

static int skeletonStateFor(int user, int s) {
  int requested = trackingRequestedAt[user];
  if (requested < 0 || s <= requested) return NITE_SKELETON_NONE;
  return s - requested <= 2 ? NITE_SKELETON_CALIBRATING : NITE_SKELETON_TRACKED;
}

static void fillUser(NiteUserData *user, int id, int flags, int skeletonState, int s) {
  memset(user, 0, sizeof(*user));
  user->id = (NiteUserId)id;
  user->state = flags;
  user->centerOfMass = (NitePoint3f){0.0f, 0.0f, 2000.0f + 100.0f * (float)id};
  user->skeleton.state = skeletonState;
  for (int j = 0; j < NITE_JOINT_COUNT; j++) {
    NiteSkeletonJoint *joint = &user->skeleton.joints[j];
    joint->jointType = j;
    joint->position.x = 100.0f * (float)j + (float)s + 0.5f;
    joint->position.y = 1000.0f - 50.0f * (float)j + 10.0f * (float)id;
    joint->position.z = 2000.0f + 10.0f * (float)s + 100.0f * (float)id;
    joint->positionConfidence = (float)(j % 3) / 2.0f;
    if (hasNoOrientation(j)) {
      joint->orientation = (NiteQuaternion){0.0f, 0.0f, 0.0f, 0.0f};
      joint->orientationConfidence = 0.0f;
    } else {
      joint->orientation = QUATERNIONS[(s + j + id) % 4];
      joint->orientationConfidence = j % 2 == 0 ? 1.0f : 0.5f;
    }
  }
}

/* Writes the 2.2 record at `slot` and widens it to the configured stride: the 2.3 layout has
 * one int after the skeleton state, the 672 layout two. */
static void storeUser(unsigned char *slot, const NiteUserData *user) {
  const size_t head = offsetof(NiteUserData, poses);
  memset(slot, 0, (size_t)stats.stride);
  memcpy(slot, user, head);
  const size_t extra = (size_t)stats.stride - sizeof(NiteUserData);
  for (size_t k = 0; k < extra; k += sizeof(int)) {
    const int marker = 0x7EADBEEF;
    memcpy(slot + head + k, &marker, sizeof(int));
  }
  memcpy(slot + head + extra, user->poses, sizeof(user->poses));
}

static void sleepMs(int ms) {
  if (ms <= 0) return;
  struct timespec pause = {ms / 1000, (long)(ms % 1000) * 1000000L};
  while (nanosleep(&pause, &pause) != 0) {
  }
}

/* ---- the NiTE2 C API ---- */

NiteStatus niteInitialize(void) {
  memset(&stats, 0, sizeof(stats));
  memset(pool, 0, sizeof(pool));
  atomic_store(&callsInFlight, 0);
  enter();
  stats.initializeCalls = 1;
  stats.stride = envInt("MOCK_NITE_STRIDE", (int)sizeof(NiteUserData));
  if (stats.stride != 664 && stats.stride != 668 && stats.stride != 672) stats.stride = 664;
  framesLimit = envInt("MOCK_NITE_FRAMES", 0);
  delayMs = envInt("MOCK_NITE_DELAY_MS", 33);
  sequenceIndex = 0;
  trackerOpen = 0;
  for (int u = 0; u < 8; u++) trackingRequestedAt[u] = -1;
  NiteStatus status = envInt("MOCK_NITE_FAIL_INIT", 0) ? NITE_STATUS_ERROR : NITE_STATUS_OK;
  leave();
  return status;
}

void niteShutdown(void) {
  enter();
  stats.shutdownCalls++;
  trackerOpen = 0;
  leave();
}

NiteStatus niteInitializeUserTracker(void **outHandle) {
  enter();
  stats.trackerInitCalls++;
  NiteStatus status = NITE_STATUS_OK;
  if (stats.initializeCalls == 0 || stats.shutdownCalls > 0 || envInt("MOCK_NITE_FAIL_TRACKER", 0)) {
    status = NITE_STATUS_ERROR;
  } else {
    trackerOpen = 1;
    *outHandle = &trackerToken;
  }
  leave();
  return status;
}

static int validHandle(void *handle) {
  if (handle == &trackerToken && trackerOpen) return 1;
  stats.violations++;
  return 0;
}

NiteStatus niteShutdownUserTracker(void *handle) {
  enter();
  NiteStatus status = NITE_STATUS_ERROR;
  if (validHandle(handle)) {
    stats.trackerShutdownCalls++;
    trackerOpen = 0;
    status = NITE_STATUS_OK;
  }
  leave();
  return status;
}

NiteStatus niteStartSkeletonTracking(void *handle, NiteUserId id) {
  enter();
  NiteStatus status = NITE_STATUS_BAD_USER_ID;
  if (validHandle(handle)) {
    if (stats.startTrackingCalls < MAX_RECORDED_IDS) stats.startTrackingIds[stats.startTrackingCalls] = id;
    stats.startTrackingCalls++;
    if (id == 1 || id == 3) {
      /* The last frame handed out has sequence index sequenceIndex - 1. */
      trackingRequestedAt[id] = sequenceIndex - 1;
      status = NITE_STATUS_OK;
    }
  }
  leave();
  return status;
}

void niteStopSkeletonTracking(void *handle, NiteUserId id) {
  enter();
  if (validHandle(handle)) {
    if (stats.stopTrackingCalls < MAX_RECORDED_IDS) stats.stopTrackingIds[stats.stopTrackingCalls] = id;
    stats.stopTrackingCalls++;
    if (id >= 0 && id < 8) trackingRequestedAt[id] = -1;
  }
  leave();
}

NiteStatus niteSetSkeletonSmoothing(void *handle, float factor) {
  enter();
  NiteStatus status = NITE_STATUS_ERROR;
  if (validHandle(handle)) {
    stats.smoothingCalls++;
    stats.lastSmoothing = factor;
    status = NITE_STATUS_OK;
  }
  leave();
  return status;
}

NiteStatus niteReadUserTrackerFrame(void *handle, NiteUserTrackerFrame **outFrame) {
  enter();
  stats.readCalls++;
  if (!validHandle(handle)) {
    leave();
    return NITE_STATUS_ERROR;
  }
  sleepMs(delayMs);
  if (framesLimit > 0 && sequenceIndex >= framesLimit) {
    leave();
    return NITE_STATUS_ERROR;
  }
  PooledFrame *pooled = NULL;
  for (int k = 0; k < FRAME_POOL; k++) {
    if (!pool[k].inUse) {
      pooled = &pool[k];
      break;
    }
  }
  if (pooled == NULL) {
    stats.violations++; /* frames are not being released */
    leave();
    return NITE_STATUS_ERROR;
  }
  const int s = sequenceIndex++;
  memset(pooled, 0, sizeof(*pooled));
  pooled->inUse = 1;
  NiteUserData user;
  int count = 0;
  fillUser(&user, 1, NITE_USER_STATE_VISIBLE | (s == 0 ? NITE_USER_STATE_NEW : 0), skeletonStateFor(1, s), s);
  storeUser(pooled->users + (size_t)count++ * (size_t)stats.stride, &user);
  if (s >= 4 && s <= 9) {
    const int flags = s == 9 ? NITE_USER_STATE_LOST : NITE_USER_STATE_VISIBLE | (s == 4 ? NITE_USER_STATE_NEW : 0);
    fillUser(&user, 3, flags, s == 9 ? NITE_SKELETON_NONE : skeletonStateFor(3, s), s);
    storeUser(pooled->users + (size_t)count++ * (size_t)stats.stride, &user);
  }
  NiteUserTrackerFrame *frame = &pooled->frame;
  frame->userCount = count;
  frame->pUser = (NiteUserData *)pooled->users;
  frame->timestamp = 5000000ULL + 33333ULL * (uint64_t)s;
  frame->frameIndex = 100 + s;
  frame->floorConfidence = 0.5f;
  frame->floor = (NitePlane){{0.0f, -1000.0f, 2500.0f}, {0.0f, 1.0f, 0.0f}};
  stats.outstandingFrames++;
  *outFrame = frame;
  leave();
  return NITE_STATUS_OK;
}

NiteStatus niteUserTrackerFrameRelease(void *handle, NiteUserTrackerFrame *frame) {
  enter();
  stats.releaseCalls++;
  NiteStatus status = NITE_STATUS_ERROR;
  if (validHandle(handle)) {
    for (int k = 0; k < FRAME_POOL; k++) {
      if (&pool[k].frame == frame && pool[k].inUse) {
        pool[k].inUse = 0;
        stats.outstandingFrames--;
        status = NITE_STATUS_OK;
      }
    }
    if (status != NITE_STATUS_OK) stats.violations++;
  }
  leave();
  return status;
}

/* ---- test hook ---- */

void mockNiteStats(MockNiteStats *out) { *out = stats; }
