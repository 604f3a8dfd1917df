/* The C interface of mslv: one flight behind an opaque handle, for testbeds written in C, for
 * binding from other languages (ctypes, cffi, Julia, MATLAB, Fortran's iso_c_binding) and for a
 * Simulink S-function. docs/testbed.md, "The C API".
 *
 * Conventions:
 * - SI units and radians; every name carries its unit.
 * - Every function that can fail returns an mslv_result (MSLV_OK = 0) and never lets a C++
 *   exception cross this boundary. mslv_last_error() then describes the failure (the file, line
 *   and key of a bad mission, the time of an integration failure), for the calling thread; it is
 *   not cleared by calls that succeed.
 * - Query functions given a NULL handle return a neutral value: NaN time, MSLV_STATUS_INVALID,
 *   "" for the phase.
 * - ABI: the structs below never change within one C ABI version (MSLV_C_ABI_VERSION); a new
 *   field makes a new version. Check mslv_c_abi_version() == MSLV_C_ABI_VERSION at start-up
 *   when the library may be swapped under a compiled program.
 * - The header is C99 (and C++). Built for Linux (ELF visibility); on Windows MSLV_C_API is
 *   empty, which suits a static library only.
 * - A handle is not thread-safe; different handles may be used on different threads at once.
 * - Nothing here allocates memory the caller must free except through the mslv_*_destroy calls.
 */
#ifndef MSLV_MSLV_C_H
#define MSLV_MSLV_C_H

#include <stddef.h>

#if defined(_WIN32)
#define MSLV_C_API
#else
#define MSLV_C_API __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
extern "C" {
#endif

/** Result of a call. */
typedef enum mslv_result {
  MSLV_OK = 0,
  MSLV_ERROR_CONFIG = 1,      /**< a bad mission, value or command (mslv::ConfigError) */
  MSLV_ERROR_INTEGRATION = 2, /**< the integration failed (mslv::IntegrationError) */
  MSLV_ERROR_IO = 3,          /**< a file could not be read or written */
  MSLV_ERROR_ARGUMENT = 4,    /**< a NULL handle or pointer, a buffer too small */
  MSLV_ERROR_INTERNAL = 5     /**< anything else (out of memory, ...) */
} mslv_result;

/** How the flight stands (mslv::Status). */
typedef enum mslv_flight_status {
  MSLV_STATUS_INVALID = -1, /**< no flight: mslv_status(NULL) */
  MSLV_RUNNING = 0,    /**< not finished: advance further */
  MSLV_ORBIT = 1,      /**< flight plan completed, perigee above flight.min_perigee_altitude_m */
  MSLV_SUBORBITAL = 2, /**< flight plan completed, perigee below it */
  MSLV_IMPACT = 3,     /**< altitude fell through flight.impact_altitude_m */
  MSLV_STALLED = 4,    /**< the speed fell to zero outside the vertical rise */
  MSLV_TIME_LIMIT = 5, /**< flight.max_time_s reached */
  MSLV_NO_LIFTOFF = 6  /**< thrust below weight on the pad */
} mslv_flight_status;

typedef struct mslv_sim mslv_sim;           /**< one flight */
typedef struct mslv_snapshot mslv_snapshot; /**< a saved point of a flight */

/** What a testbed reads at the current time (mslv::NavigationState; frames in docs/testbed.md). */
typedef struct mslv_navigation {
  double t_s;
  double lat_rad, lon_rad, alt_m; /**< geodetic on WGS-84 (geocentric on a sphere); lon in (-pi, pi] */
  double r_eci_m[3], v_eci_mps[3];
  double r_ecef_m[3], v_ecef_mps[3]; /**< v_ecef: Earth-relative velocity */
  double v_ned_mps[3];
  double q_ned_from_body[4]; /**< w, x, y, z (scalar first): v_ned = q v_body q* */
  double q_eci_from_body[4];
  double roll_rad, pitch_rad, yaw_rad;  /**< 3-2-1 Euler angles of the body against NED */
  double specific_force_body_mps2[3];   /**< what an accelerometer measures, body axes */
  double mass_kg;
  double speed_mps;   /**< Earth-relative speed */
  double airspeed_mps;
  double mach;
  double dynamic_pressure_Pa;
  double thrust_N;
  int phase_index;    /**< 0-based into the flight plan */
  int stage_index;    /**< 0-based lowest attached stage */
} mslv_navigation;

/** The library's version, "MAJOR.MINOR.PATCH", and its C ABI version (MSLV_C_ABI_VERSION of the
 *  header it was built with: a program compiled against another one must not use it). */
MSLV_C_API const char* mslv_version(void);
MSLV_C_API int mslv_c_abi_version(void);
#define MSLV_C_ABI_VERSION 1

/** The last error of this thread: a message naming what failed; "" when none. Valid until the
 *  next failing call on this thread. */
MSLV_C_API const char* mslv_last_error(void);
MSLV_C_API const char* mslv_result_name(mslv_result r);
MSLV_C_API const char* mslv_flight_status_name(mslv_flight_status s);

/** Creates a flight from a mission file (TOML, docs/mission-format.md), or from the text of one
 *  (`base_dir`: where its table files are; NULL for "."; `name`: for messages, NULL for
 *  "<string>"). On failure *out is NULL. */
MSLV_C_API mslv_result mslv_create_from_file(const char* path, mslv_sim** out);
MSLV_C_API mslv_result mslv_create_from_string(const char* toml, const char* base_dir, const char* name,
                                               mslv_sim** out);
/** Destroys a flight (NULL is allowed). */
MSLV_C_API void mslv_destroy(mslv_sim* sim);

/** Sets the command of the phases whose steering law is "sampled", held until the next call
 *  (docs/testbed.md): the thrust axis by angle of attack and sideslip against the Earth-relative
 *  velocity, or by pitch (elevation above the local horizontal) and yaw (azimuth from north);
 *  throttle 0..1. A value out of range is MSLV_ERROR_CONFIG and leaves the command unchanged. */
MSLV_C_API mslv_result mslv_set_command_angles(mslv_sim* sim, double alpha_rad, double beta_rad, double throttle);
MSLV_C_API mslv_result mslv_set_command_attitude(mslv_sim* sim, double pitch_rad, double yaw_rad, double throttle);

/** Flies until mission time t_s or an ending; *status (may be NULL) tells which. mslv_run flies
 *  to the end. After MSLV_ERROR_INTEGRATION the flight cannot go on (restore a snapshot). */
MSLV_C_API mslv_result mslv_advance_to(mslv_sim* sim, double t_s, mslv_flight_status* status);
MSLV_C_API mslv_result mslv_run(mslv_sim* sim, mslv_flight_status* status);

/** The current time [s], status and phase name (valid until the flight's phase changes). */
MSLV_C_API double mslv_time_s(const mslv_sim* sim);
MSLV_C_API mslv_flight_status mslv_status(const mslv_sim* sim);
MSLV_C_API const char* mslv_phase_name(const mslv_sim* sim);

/** The navigation state at the current time. */
MSLV_C_API mslv_result mslv_navigation_state(const mslv_sim* sim, mslv_navigation* out);
/** The flight-path state vector (docs/outputs.md; mslv_state_size() values, named by
 *  mslv_state_name(i)) into `out` of `n` doubles. */
MSLV_C_API size_t mslv_state_size(void);
MSLV_C_API const char* mslv_state_name(size_t i);
MSLV_C_API mslv_result mslv_state(const mslv_sim* sim, double* out, size_t n);

/** The summary of the flight so far (final once the status is not MSLV_RUNNING). */
typedef struct mslv_summary {
  int status; /**< an mslv_flight_status */
  double t_final_s;
  double alt_m, speed_mps, inertial_speed_mps, mass_kg;
  double perigee_alt_m, apogee_alt_m, inclination_rad, eccentricity;
  double max_q_Pa, max_axial_accel_g;
  double steps; /**< integrator steps (a whole number) */
} mslv_summary;
MSLV_C_API mslv_result mslv_get_summary(const mslv_sim* sim, mslv_summary* out);

/** Snapshots (docs/testbed.md): save the flight now, restore it later on this or another handle
 *  of the same program; it then continues bit-identically. */
MSLV_C_API mslv_result mslv_save_state(const mslv_sim* sim, mslv_snapshot** out);
MSLV_C_API mslv_result mslv_restore_state(mslv_sim* sim, const mslv_snapshot* snapshot);
MSLV_C_API void mslv_snapshot_destroy(mslv_snapshot* snapshot);

/** Writes the outputs of the flight so far: the trajectory CSV, the event table CSV and the
 *  summary JSON of docs/outputs.md. Any path may be NULL (not written); written all or nothing. */
MSLV_C_API mslv_result mslv_write_outputs(const mslv_sim* sim, const char* trajectory_csv, const char* events_csv,
                                          const char* summary_json);

#ifdef __cplusplus
}
#endif

#endif /* MSLV_MSLV_C_H */
