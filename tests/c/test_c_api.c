/* The C API (include/mslv/mslv_c.h) from a C program: errors, a 100 Hz closed loop on held
 * attitude commands checked against the same pitch program flown continuously, the navigation
 * state against the flight-path state, a snapshot that continues bit-identically, and outputs.
 * Usage: test_c_api WORK_DIR */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mslv/mslv_c.h"

static int failures = 0;
#define CHECK(cond)                                                        \
  do {                                                                     \
    if (!(cond)) {                                                         \
      fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
      ++failures;                                                          \
    }                                                                      \
  } while (0)
#define REQUIRE_OK(call)                                                                   \
  do {                                                                                     \
    mslv_result r_ = (call);                                                               \
    if (r_ != MSLV_OK) {                                                                   \
      fprintf(stderr, "%s:%d: %s: %s: %s\n", __FILE__, __LINE__, #call, mslv_result_name(r_), \
              mslv_last_error());                                                          \
      exit(1);                                                                             \
    }                                                                                      \
  } while (0)

static const double kDeg = 3.14159265358979323846 / 180.0;

/* An air-launched single stage burning 60 s: `steering` is the phase's steering table. */
static char* mission_text(const char* steering) {
  static const char* fmt =
      "name = \"c_api_burn\"\n"
      "[launch]\nlatitude_deg = 5.0\nlongitude_deg = -50.0\naltitude_m = 12000.0\nspeed_m_s = 230.0\n"
      "flight_path_angle_deg = 20.0\nazimuth_deg = 90.0\n"
      "[atmosphere]\nmodel = \"us76\"\n[gravity]\nmodel = \"j2\"\n"
      "[[vehicle.stage]]\nname = \"S\"\ninert_mass_kg = 300.0\npropellant_mass_kg = 1200.0\nisp_vac_s = 290.0\n"
      "thrust_vac_N = 40000.0\nreference_area_m2 = 1.0\naero = { drag = \"constant\", cd = 0.3, lift_slope_per_rad = 2.0 }\n"
      "[[flight.phase]]\nname = \"burn\"\nthrust = true\nsteering = %s\nend = { duration_s = 60.0 }\n"
      "[integrator]\nrtol = 1.0e-10\n[output]\ndt_s = 10.0\ndrop_impacts = false\n";
  char* text = malloc(strlen(fmt) + strlen(steering) + 1);
  sprintf(text, fmt, steering);
  return text;
}

/* The host's guidance: pitch 30 deg falling 1/3 deg/s, yaw east. */
static double pitch_at(double t) { return (30.0 - t / 3.0) * kDeg; }

/* Flies ticks [k0, k_end) at 100 Hz, commanding the program; returns the status. */
static mslv_flight_status fly(mslv_sim* sim, long k0, long k_end) {
  mslv_flight_status st = mslv_status(sim);
  for (long k = k0; k < k_end && st == MSLV_RUNNING; ++k) {
    REQUIRE_OK(mslv_set_command_attitude(sim, pitch_at(0.01 * k), 90.0 * kDeg, 1.0));
    REQUIRE_OK(mslv_advance_to(sim, 0.01 * (k + 1), &st));
  }
  return st;
}

int main(int argc, char** argv) {
  const char* work = argc > 1 ? argv[1] : ".";
  CHECK(mslv_c_abi_version() == MSLV_C_ABI_VERSION);
  CHECK(strlen(mslv_version()) >= 5);

  /* Errors: a missing file, a bad key (named with its line), NULL handles, a bad command. */
  mslv_sim* sim = (mslv_sim*)1;
  CHECK(mslv_create_from_file("/nonexistent/mission.toml", &sim) != MSLV_OK);
  CHECK(sim == NULL);
  CHECK(strstr(mslv_last_error(), "/nonexistent/mission.toml") != NULL);
  CHECK(mslv_create_from_string("name = \"x\"\n[launch]\nlatitude_dg = 5.0\n", NULL, "bad.toml", &sim) ==
        MSLV_ERROR_CONFIG);
  CHECK(strstr(mslv_last_error(), "bad.toml:3") != NULL);
  CHECK(strstr(mslv_last_error(), "latitude_dg") != NULL);
  CHECK(mslv_advance_to(NULL, 1.0, NULL) == MSLV_ERROR_ARGUMENT);
  CHECK(strstr(mslv_last_error(), "sim is NULL") != NULL);
  mslv_destroy(NULL);

  /* The same pitch program flown continuously (an attitude table) and at 100 Hz held. */
  char* table = mission_text("{ law = \"attitude_table\", time_s = [0.0, 60.0], pitch_deg = [30.0, 10.0], "
                             "yaw_deg = [90.0, 90.0] }");
  char* sampled = mission_text("{ law = \"sampled\" }");
  mslv_sim* cont = NULL;
  REQUIRE_OK(mslv_create_from_string(table, NULL, "table.toml", &cont));
  mslv_flight_status st;
  REQUIRE_OK(mslv_run(cont, &st));
  CHECK(st == MSLV_SUBORBITAL);
  mslv_summary sc;
  REQUIRE_OK(mslv_get_summary(cont, &sc));

  REQUIRE_OK(mslv_create_from_string(sampled, NULL, "sampled.toml", &sim));
  CHECK(mslv_set_command_attitude(sim, 0.0, 0.0, 2.0) == MSLV_ERROR_CONFIG);
  CHECK(strstr(mslv_last_error(), "throttle") != NULL);
  CHECK(fly(sim, 0, 3000) == MSLV_RUNNING);
  CHECK(fabs(mslv_time_s(sim) - 30.0) < 1e-12);
  CHECK(strcmp(mslv_phase_name(sim), "burn") == 0);

  /* Navigation against the flight-path state; the attitude is the command in force. */
  mslv_navigation nav;
  double x[32];
  CHECK(mslv_state_size() <= 32);
  CHECK(mslv_state(sim, x, 2) == MSLV_ERROR_ARGUMENT);
  REQUIRE_OK(mslv_state(sim, x, 32));
  CHECK(strcmp(mslv_state_name(0), "r_m") == 0);
  REQUIRE_OK(mslv_navigation_state(sim, &nav));
  const double r = sqrt(nav.r_eci_m[0] * nav.r_eci_m[0] + nav.r_eci_m[1] * nav.r_eci_m[1] + nav.r_eci_m[2] * nav.r_eci_m[2]);
  CHECK(fabs(r - x[0]) < 1e-6);
  const double vn = sqrt(nav.v_ned_mps[0] * nav.v_ned_mps[0] + nav.v_ned_mps[1] * nav.v_ned_mps[1] + nav.v_ned_mps[2] * nav.v_ned_mps[2]);
  CHECK(fabs(vn - x[3]) < 1e-9);
  CHECK(fabs(nav.pitch_rad - pitch_at(29.99)) < 1e-9);
  CHECK(fabs(nav.yaw_rad - 90.0 * kDeg) < 1e-9);
  const double* q = nav.q_ned_from_body;
  CHECK(fabs(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3] - 1.0) < 1e-14);
  CHECK(nav.specific_force_body_mps2[0] > 20.0);
  CHECK(nav.mass_kg == x[6]);
  CHECK(nav.phase_index == 0 && nav.stage_index == 0);

  /* Snapshot at 30 s: the rest of the flight, rewound and flown again, is bit-identical. */
  mslv_snapshot* snap = NULL;
  REQUIRE_OK(mslv_save_state(sim, &snap));
  CHECK(fly(sim, 3000, 100000) == MSLV_SUBORBITAL);
  double end_a[32], end_b[32];
  REQUIRE_OK(mslv_state(sim, end_a, 32));
  REQUIRE_OK(mslv_restore_state(sim, snap));
  CHECK(fabs(mslv_time_s(sim) - 30.0) < 1e-12);
  mslv_sim* fork = NULL;
  REQUIRE_OK(mslv_create_from_string(sampled, NULL, "sampled.toml", &fork));
  REQUIRE_OK(mslv_restore_state(fork, snap));
  mslv_snapshot_destroy(snap);
  CHECK(fly(sim, 3000, 100000) == MSLV_SUBORBITAL);
  REQUIRE_OK(mslv_state(sim, end_b, 32));
  CHECK(memcmp(end_a, end_b, mslv_state_size() * sizeof(double)) == 0);
  CHECK(fly(fork, 3000, 100000) == MSLV_SUBORBITAL);
  REQUIRE_OK(mslv_state(fork, end_b, 32));
  CHECK(memcmp(end_a, end_b, mslv_state_size() * sizeof(double)) == 0);

  /* The held flight converges on the continuous one: 1.5 m of altitude at 100 Hz (first order in
   * the tick: tests/cpp/test_sampled_command.cpp). */
  mslv_summary ss;
  REQUIRE_OK(mslv_get_summary(sim, &ss));
  fprintf(stderr, "continuous alt %.3f m, held at 100 Hz %.3f m\n", sc.alt_m, ss.alt_m);
  CHECK(fabs(ss.alt_m - sc.alt_m) < 3.0);
  CHECK(fabs(ss.alt_m - sc.alt_m) > 0.1);
  CHECK(ss.alt_m > 20000.0);

  /* Outputs, all or nothing. */
  char traj[4096], summary[4096];
  snprintf(traj, sizeof traj, "%s/c_api_trajectory.csv", work);
  snprintf(summary, sizeof summary, "%s/c_api_summary.json", work);
  REQUIRE_OK(mslv_write_outputs(sim, traj, NULL, summary));
  FILE* f = fopen(traj, "r");
  CHECK(f != NULL);
  if (f) {
    char header[64] = {0};
    CHECK(fgets(header, sizeof header, f) != NULL);
    CHECK(strncmp(header, "t_s,", 4) == 0);
    fclose(f);
  }
  CHECK(mslv_write_outputs(sim, "/nonexistent/dir/t.csv", NULL, NULL) == MSLV_ERROR_IO);
  CHECK(strstr(mslv_last_error(), "/nonexistent/dir/t.csv") != NULL);

  mslv_destroy(sim);
  mslv_destroy(fork);
  mslv_destroy(cont);
  free(table);
  free(sampled);
  if (failures) fprintf(stderr, "%d check(s) failed\n", failures);
  else fprintf(stderr, "test_c_api: all checks passed\n");
  return failures ? 1 : 0;
}
