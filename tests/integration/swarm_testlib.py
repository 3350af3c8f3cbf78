"""Helpers for the process-level tests: start the swarm, read the monitor,
wait for log lines. Every wait is bounded in time."""
import json
import os
import signal
import subprocess
import time

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LOCAL_DDS = "file://" + os.path.join(REPO, "deploy", "cyclonedds", "local.xml")


def env_with_local_dds(extra_uri=""):
    env = dict(os.environ)
    env["CYCLONEDDS_URI"] = LOCAL_DDS + ("," + extra_uri if extra_uri else "")
    return env


def wait_for(predicate, timeout_s, period_s=0.2, what="condition"):
    """Polls predicate() until it returns a truthy value or the timeout."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(period_s)
    raise AssertionError(f"timed out after {timeout_s} s waiting for {what}")


def monitor_snapshot(bin_dir, domain_id, window_s=1.0):
    out = subprocess.run(
        [os.path.join(bin_dir, "swarm-monitor"), "--once", "--json", "--domain-id", str(domain_id),
         "--window", str(window_s)],
        env=env_with_local_dds(), capture_output=True, text=True, timeout=30)
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)


def agents_by_id(snapshot):
    return {a["id"]: a for a in snapshot["agents"]}


def read_file(path):
    try:
        with open(path) as f:
            return f.read()
    except FileNotFoundError:
        return ""


def read_pids(run_dir):
    pids = {}
    for line in read_file(os.path.join(run_dir, "pids")).splitlines():
        name, pid = line.split()
        pids[name] = int(pid)
    return pids


def stop_group(proc, sig=signal.SIGINT, timeout_s=30):
    """Sends sig to the process and waits; kills the group if it hangs."""
    if proc.poll() is None:
        proc.send_signal(sig)
    try:
        return proc.wait(timeout=timeout_s)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
        raise AssertionError(f"process {proc.args} did not stop within {timeout_s} s")


def launch_mission(bin_dir, scenario, run_dir, domain_id, agents=5, timeout_s=1200):
    """Flies one mission with the launcher until it ends; returns the
    CompletedProcess (stdout holds the launcher's lines)."""
    return subprocess.run(
        [os.path.join(REPO, "deploy", "launch_local.sh"), "--agents", str(agents), "--config", scenario,
         "--run-dir", run_dir, "--domain-id", str(domain_id), "--build-dir", bin_dir],
        capture_output=True, text=True, timeout=timeout_s)


def start_launcher(bin_dir, scenario, run_dir, domain_id, agents=5, extra=()):
    """Starts the launcher in its own session (so that a test can signal
    single processes and, if needed, the whole group); returns the Popen.
    Stop it with stop_group(proc, signal.SIGTERM)."""
    return subprocess.Popen(
        [os.path.join(REPO, "deploy", "launch_local.sh"), "--agents", str(agents), "--config", scenario,
         "--run-dir", run_dir, "--domain-id", str(domain_id), "--build-dir", bin_dir, *extra],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, start_new_session=True)


def log_time(line):
    """Wall time (epoch s) of a spdlog line '[2026-12-12 14:24:13.783] ...'."""
    import datetime
    stamp = line[1:line.index("]")]
    return datetime.datetime.strptime(stamp, "%Y-%m-%d %H:%M:%S.%f").timestamp()
