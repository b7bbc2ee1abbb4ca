// trishake-fastdds submit: a profile to the daemon, its results as the CSV
// `trishake predict` writes for the same profile.
#include <cinttypes>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <memory>

#include <unistd.h>

#include "commands.hpp"
#include "record.hpp"
#include "submit.hpp"
#include "trishake/client_record.h"

namespace tsf {

static const char *const submit_cmd = "submit";

enum { OPT_MODE = OPT_FIRST_FREE, OPT_REQUEST_ID };

static const char submit_help[] =
    "usage: trishake-fastdds submit [--profile NAME] [--x SPEC]... [--y SPEC]...\n"
    "                               [--theta SPEC]... [--rate HZ] [--duration S]\n"
    "                               [--ramp S] [--mode predict|run] [--bench ID]\n"
    "                               [--domain N] [--secure DIR] [--timeout S]\n"
    "                               [--request-id ID] [--record FILE [record options]]\n"
    "                               [--out FILE|-]\n"
    "\n"
    "`trishake submit` over Fast DDS: sends a profile to the trishake daemon serving\n"
    "--bench and writes the commands and forces it returns, one CSV row per sample,\n"
    "exactly as `trishake predict` writes them. --mode predict (default) computes as\n"
    "fast as this client reads; --mode run drives the bench in real time. On SIGINT\n"
    "or SIGTERM the request is aborted on the daemon, what arrived is kept as\n"
    "FILE.partial and the exit status is 6; a second signal exits at once (130, 143).\n"
    "Participant QoS: the Fast DDS XML profile \"trishake\" (or $TRISHAKE_FASTDDS_PROFILE)\n"
    "from $FASTRTPS_DEFAULT_PROFILES_FILE, else Fast DDS's defaults.\n"
    "\n" TSC_PROFILE_HELP "\n" TSC_RECORD_HELP
    "  (--scale auto fits to the robot and limits of the daemon's ServerInfo)\n\n"
    "Other options:\n"
    "  --mode MODE       predict or run (default predict)\n"
    TSF_NET_HELP
    "  --timeout S       give up after S seconds (default: 30 + the duration)\n"
    "  --request-id ID   use this request id (default: a fresh unique one)\n"
    "  -o, --out FILE    the CSV (FILE.tmp renamed when complete); '-' = stdout\n"
    "  -h, --help        this help\n"
    "\n"
    "Exit status: 0 done, 1 error (lost data, I/O, DDS), 2 bad input, 3 a predict\n"
    "broke a limit (written in full), 5 rejected by the server (its reason on\n"
    "stderr), 6 aborted or failed on the server, 7 timed out or the server was lost.\n";

struct SubmitOptions {
  tsc_profile_args profile;
  tsc_record_args record;
  NetOptions net;
  trishake::Mode mode = trishake::MODE_PREDICT;
  std::string request_id; // empty: a fresh one
  const char *out_path = nullptr;
};

// One option of submit's own, or a profile option.
static int submit_option(SubmitOptions *o, int id, const char *arg) {
  switch (id) {
  case 'o':
    o->out_path = arg;
    return TSC_EXIT_OK;
  case OPT_MODE:
    if (std::strcmp(arg, "predict") == 0 || std::strcmp(arg, "run") == 0) {
      o->mode = arg[0] == 'p' ? trishake::MODE_PREDICT : trishake::MODE_RUN;
      return TSC_EXIT_OK;
    }
    error(submit_cmd, "--mode: must be predict or run, got '%s'", arg);
    return TSC_EXIT_USAGE;
  case OPT_REQUEST_ID:
    if (!arg[0] || std::strlen(arg) >= id_max) {
      error(submit_cmd, "--request-id: must be 1 to %zu bytes", id_max - 1);
      return TSC_EXIT_USAGE;
    }
    o->request_id = arg;
    return TSC_EXIT_OK;
  default: {
    char err[256];
    const int st = tsc_record_is_opt(id) ? tsc_record_opt(&o->record, id, arg, err, sizeof err)
                                         : tsc_profile_opt(&o->profile, id, arg, err, sizeof err);
    if (st != TSC_EXIT_OK)
      error(submit_cmd, "%s", err);
    return st;
  }
  }
}

// Progress on stderr when it is a terminal, as `trishake submit` shows it.
static Submitter::Progress progress_line() {
  if (!isatty(STDERR_FILENO))
    return nullptr;
  return [](uint64_t samples, const trishake::RequestStatus *st) {
    (void)std::fprintf(stderr, "\r%s: %" PRIu64 "/%" PRIu64 " samples  %-12s", submit_cmd, samples,
                       st ? st->samples_total() : uint64_t{0},
                       st ? state_name(st->state()) + 4 : "SUBMITTED");
  };
}

// Says how it ended, as `trishake submit` does; returns the exit status.
static int report(const Outcome &r, const std::string &request_id, bool progress) {
  if (progress)
    (void)std::fputc('\n', stderr);
  const trishake::RequestStatus *st = r.last_status ? &*r.last_status : nullptr;
  if (st && st->server_ramp())
    (void)std::fprintf(stderr, "%s %s: the server applied its default ramp of %g s\n",
                       program_name, submit_cmd, st->ramp_s());
  switch (r.exit_status) {
  case TSC_EXIT_OK:
  case TSC_EXIT_LIMIT:
    if (st && !st->message().empty())
      (void)std::fprintf(stderr, "%s %s: %s: %s\n", program_name, submit_cmd, request_id.c_str(),
                         st->message().c_str());
    break;
  case TSC_EXIT_REJECTED:
  case TSC_EXIT_ABORTED:
    if (st && r.message.empty()) {
      // "REQ_REJECTED" -> "REJECTED", "REASON_LIMIT_FORCE" -> "LIMIT_FORCE"
      error(submit_cmd, "%s %s (%s): %s", request_id.c_str(), state_name(st->state()) + 4,
            reason_name(st->reason()) + 7, st->message().c_str());
      break;
    }
    [[fallthrough]];
  default:
    error(submit_cmd, "%s: %s", request_id.c_str(), r.message.c_str());
  }
  return r.exit_status;
}

// Interrupted (SIGINT, SIGTERM): the request was aborted on the daemon;
// what arrived is kept as FILE.partial, as `trishake submit` keeps it.
static int keep_partial(tsc_sample_file *out, const Outcome &r, const std::string &id, int sig,
                        bool progress) {
  if (progress)
    (void)std::fputc('\n', stderr);
  const char *sig_name = sig == SIGTERM ? "SIGTERM" : "SIGINT";
  const trishake::RequestStatus *st = r.last_status ? &*r.last_status : nullptr;
  const std::string end = st && is_terminal(st->state())
                              ? std::string(state_name(st->state()) + 4) + " (" +
                                    (reason_name(st->reason()) + 7) + ")"
                              : r.message;
  if (r.samples == 0) {
    tsc_sample_file_discard(out);
    error(submit_cmd, "%s: interrupted by %s: %s; no samples received, no file written",
          id.c_str(), sig_name, end.c_str());
    return TSC_EXIT_ABORTED;
  }
  char kept[4200], err[512];
  if (tsc_sample_file_keep_partial(out, nullptr, kept, sizeof kept, err, sizeof err) !=
      TSC_EXIT_OK) {
    error(submit_cmd, "%s", err);
    return TSC_EXIT_ERROR;
  }
  error(submit_cmd, "%s: interrupted by %s: %s; the %" PRIu64 " samples received are in %s",
        id.c_str(), sig_name, end.c_str(), r.samples, kept);
  return TSC_EXIT_ABORTED;
}

// The loaded record until tsc_record_motion_bind takes it over.
struct RecordFree {
  void operator()(tsr_record *r) const { tsr_record_free(r); }
};
using RecordPtr = std::unique_ptr<tsr_record, RecordFree>;

// The record as played (scaled, with its spline); freed on every way out.
struct Motion {
  tsc_record_motion m{};
  Motion() = default;
  Motion(const Motion &) = delete;
  Motion &operator=(const Motion &) = delete;
  ~Motion() { tsc_record_motion_free(&m); }
};

// Scales the loaded record (--scale: auto fits it to the robot and limits
// the daemon describes in its ServerInfo) and binds it to *v, as `trishake
// submit` does; says the scale on stderr. A record longer than the daemon
// plays is refused here, before anything is sent (exit 5, as the C client).
static int bind_record(const trishake::ServerInfo &info, const SubmitOptions &o, RecordPtr disp,
                       tsc_profile_view *v, Motion *motion) {
  const tsk_robot robot = robot_from_wire(info.robot());
  tsk_model model;
  tsk_diag diag{};
  if (tsk_model_init(&model, &robot, &diag) != TSK_OK) {
    error(submit_cmd, "the robot of bench \"%s\" (its ServerInfo): %s", info.bench_id().c_str(),
          diag.msg);
    return TSC_EXIT_ERROR;
  }
  char err[512];
  const int st =
      tsc_record_motion_bind(&motion->m, &o.record, disp.release(), &model, v, err, sizeof err);
  if (st != TSC_EXIT_OK) {
    error(submit_cmd, "%s", err);
    return st;
  }
  tsc_record_describe_scale(&motion->m, err, sizeof err);
  (void)std::fprintf(stderr, "%s %s: %s: %s\n", program_name, submit_cmd, o.record.path, err);
  std::string why;
  if (!record_fits_daemon(info, motion->m.disp->n, &why)) {
    error(submit_cmd, "%s", why.c_str());
    return TSC_EXIT_REJECTED;
  }
  return TSC_EXIT_OK;
}

// Connects, scales the record if there is one, submits, follows; commits
// the CSV only when the answer is complete (an aborted run that ramped down
// is: its rows are what the bench did, down to rest).
static int exchange(const SubmitOptions &o, tsc_profile_view view, RecordPtr disp,
                    StopSignal &stop) {
  const double timeout_s = o.net.timeout_given ? o.net.timeout_s : 30.0 + view.profile.duration_s;
  const auto t0 = Clock::now();
  Identity who("fastdds-submit");
  Session session(o.net, who.client_name(), stop);
  Submitter submitter(session, who);
  const double connect_s = timeout_s < 10.0 ? timeout_s : 10.0;
  const trishake::ServerInfo *info = submitter.connect(o.net.bench_id, deadline_in(connect_s));
  if (!info) {
    if (stop.requested()) {
      error(submit_cmd, "interrupted before anything was sent");
      return TSC_EXIT_ABORTED;
    }
    error(submit_cmd, "no server for bench \"%s\" answered within %g s%s", o.net.bench_id.c_str(),
          connect_s,
          session.no_server_hint().c_str());
    return TSC_EXIT_TIMEOUT;
  }
  Motion motion;
  if (disp) {
    const int bound = bind_record(*info, o, std::move(disp), &view, &motion);
    if (bound != TSC_EXIT_OK)
      return bound;
    // A fit makes whole predictions (up to about a second): a signal
    // during it need not reach the daemon.
    if (stop.requested()) {
      error(submit_cmd, "interrupted before anything was sent");
      return TSC_EXIT_ABORTED;
    }
  }
  tsc_sample_file out;
  char err[256];
  int st = tsc_sample_file_open(&out, o.out_path, TSC_FORMAT_CSV, false, nullptr, err, sizeof err);
  if (st != TSC_EXIT_OK) {
    error(submit_cmd, "%s", err);
    return st;
  }
  const std::string id = o.request_id.empty() ? who.next_id() : o.request_id;
  const trishake::ProfileRequest rq =
      make_request(view, o.mode, o.net.bench_id, id, who, motion.m.disp);
  const Submitter::Progress progress = progress_line();
  stop.doomed_file(out.out.tmp_path);
  Outcome r;
  try {
    r = submitter.run(rq, &out, timeout_s - seconds_since(t0), progress);
  } catch (...) {
    stop.doomed_file(nullptr);
    tsc_sample_file_discard(&out);
    throw;
  }
  stop.doomed_file(nullptr);
  if (stop.requested() && r.exit_status == TSC_EXIT_ABORTED)
    return keep_partial(&out, r, id, stop.signal(), progress != nullptr);
  if (r.exit_status == TSC_EXIT_OK || r.exit_status == TSC_EXIT_LIMIT ||
      (r.exit_status == TSC_EXIT_ABORTED && r.complete)) {
    st = tsc_sample_file_commit(&out, nullptr, err, sizeof err);
    if (st != TSC_EXIT_OK) {
      error(submit_cmd, "%s", err);
      return st;
    }
  } else {
    tsc_sample_file_discard(&out);
  }
  return report(r, id, progress != nullptr);
}

int cmd_submit(int argc, char **argv, StopSignal &stop) {
  static const struct option opts[] = {
      TSC_PROFILE_LONG_OPTIONS,
      TSC_RECORD_LONG_OPTIONS,
      TSF_NET_LONG_OPTIONS,
      {"timeout", required_argument, nullptr, OPT_TIMEOUT},
      {"mode", required_argument, nullptr, OPT_MODE},
      {"request-id", required_argument, nullptr, OPT_REQUEST_ID},
      {"out", required_argument, nullptr, 'o'},
      {"help", no_argument, nullptr, 'h'},
      {nullptr, 0, nullptr, 0},
  };
  SubmitOptions o;
  tsc_profile_args_init(&o.profile);
  tsc_record_args_init(&o.record);
  const int st = run_command(
      {submit_cmd, submit_help, opts, ":ho:"}, argc, argv, &o.net,
      [&](int id, const char *arg) { return submit_option(&o, id, arg); },
      [&] {
        // The record is read and processed before anything talks to the
        // network: a bad file is a usage error whether a daemon runs or not.
        tsr_record *loaded = nullptr;
        char err[512];
        int checked = o.record.path
                          ? tsc_record_load(&o.record, o.record.path, &loaded, err, sizeof err)
                          : TSC_EXIT_OK;
        RecordPtr disp(loaded);
        tsc_profile_view view;
        if (checked == TSC_EXIT_OK)
          checked = tsc_record_view(&o.profile, disp.get(), &view, err, sizeof err);
        if (checked != TSC_EXIT_OK) {
          error(submit_cmd, "%s", err);
          return checked;
        }
        return exchange(o, view, std::move(disp), stop);
      });
  tsc_profile_args_free(&o.profile);
  return st;
}

} // namespace tsf
