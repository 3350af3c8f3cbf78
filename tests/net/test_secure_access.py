#!/usr/bin/env python3
"""DDS Security access test, on the loopback interface.

With credentials from deploy/security/make_security.sh, four probes run at
the same time on one domain:
  - a listener with agent2's identity (agents may read gs/*),
  - a publisher with the ground station's identity (mission id 501): the
    positive control, it must reach the listener,
  - a publisher without any security (mission id 502),
  - a publisher with agent1's identity (mission id 503): agents may not
    write gs/mission or gs/command,
  - a publisher with agent1's identity but forged permissions (mission id
    504) that grant it everything, signed by a CA of its own: its local
    access control accepts them, so only the other participants' checks
    (against the real permissions CA) can keep it out,
  - and a listener without security, which must not see the ground station's
    samples either.
Three more publishers with agent1's identity write swarm/heartbeat: as UAV 1
in its own partition uav1 (the positive control), as UAV 2 from partition
uav1 (access control lets the writer in; every reader drops the samples:
their uav_id is not the writer's partition's UAV), and as UAV 2 in partition
uav2 (access control refuses the writer: agent1 is granted uav1 only).
Every publisher sends well-formed missions and ABORT commands, so the only
thing that can keep them from the listener is DDS Security."""
import argparse
import os
import re
import shutil
import subprocess
import sys
import time

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LOCAL_DDS = os.path.join(REPO, "deploy", "cyclonedds", "local.xml")
MAKE_SECURITY = os.path.join(REPO, "deploy", "security", "make_security.sh")
LISTEN_S = 12.0
PUBLISH_S = 8.0
# Listeners start first so that they are matched before the first write.
PUBLISH_AFTER_S = 1.5
GS_ID, PLAIN_ID, AGENT_ID, FORGED_ID = 501, 502, 503, 504


def forge_identity(sec, out_dir):
    """agent1's real identity with permissions and governance signed by a
    rogue CA; returns the path of its Cyclone security section."""
    os.makedirs(out_dir)
    key, cert = os.path.join(out_dir, "rogue_ca_key.pem"), os.path.join(out_dir, "rogue_ca.pem")
    run = lambda *cmd: subprocess.run(cmd, check=True, capture_output=True, timeout=60)
    run("openssl", "ecparam", "-name", "prime256v1", "-genkey", "-noout", "-out", key)
    run("openssl", "req", "-x509", "-new", "-key", key, "-sha256", "-days", "30", "-subj", "/C=GR/O=Rogue/CN=Rogue CA",
        "-out", cert)
    with open(os.path.join(sec, "permissions.xml")) as f:
        permissions = f.read()
    # agent1's grant, widened to publish and subscribe everything.
    start = permissions.index('<grant name="agent1_grant">')
    end = permissions.index("</grant>", start) + len("</grant>")
    grant = re.sub(r"<publish>.*?</publish>", "<publish><topics><topic>*</topic></topics></publish>",
                   permissions[start:end])
    forged = permissions[:permissions.index("<grant ")] + grant + "\n  </permissions>\n</dds>\n"
    with open(os.path.join(out_dir, "permissions.xml"), "w") as f:
        f.write(forged)
    shutil.copy(os.path.join(sec, "governance.xml"), os.path.join(out_dir, "governance.xml"))
    for doc in ("governance", "permissions"):
        run("openssl", "smime", "-sign", "-in", os.path.join(out_dir, doc + ".xml"), "-text", "-out",
            os.path.join(out_dir, doc + ".p7s"), "-signer", cert, "-inkey", key)
    with open(os.path.join(sec, "config", "agent1.xml")) as f:
        config = f.read()
    config = re.sub(r"<PermissionsCA>.*?</PermissionsCA>", f"<PermissionsCA>file:{cert}</PermissionsCA>", config)
    config = re.sub(r"<Governance>.*?</Governance>",
                    f"<Governance>file:{os.path.join(out_dir, 'governance.p7s')}</Governance>", config)
    config = re.sub(r"<Permissions>.*?</Permissions>",
                    f"<Permissions>file:{os.path.join(out_dir, 'permissions.p7s')}</Permissions>", config)
    path = os.path.join(out_dir, "agent1-forged.xml")
    with open(path, "w") as f:
        f.write(config)
    return path


def uri(security_dir, identity):
    """identity: a name in security_dir/config, a path to a section, or None."""
    parts = ["file://" + LOCAL_DDS]
    if identity and os.path.isabs(identity):
        parts.append("file://" + identity)
    elif identity:
        parts.append("file://" + os.path.join(security_dir, "config", identity + ".xml"))
    return ",".join(parts)


def start(probe, args, security_dir, identity, domain_id, log_path):
    env = dict(os.environ)
    env["CYCLONEDDS_URI"] = uri(security_dir, identity)
    log = open(log_path, "w")
    return subprocess.Popen([probe, "--domain-id", str(domain_id)] + args, env=env, stdout=subprocess.PIPE,
                            stderr=log, text=True)


def result(proc, name, timeout_s):
    try:
        out, _ = proc.communicate(timeout=timeout_s)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()
        raise AssertionError(f"{name} did not finish within {timeout_s} s")
    line = next((l for l in out.splitlines() if l.startswith("probe ")), "")
    print(f"{name}: rc={proc.returncode} {line}")
    assert proc.returncode == 0, f"{name} failed: {out}"
    return dict(re.findall(r"(\w+)=(\S+)", line))


def ids(counts):
    """'501:12,502:3' -> {501: 12, 502: 3}; 'none' -> {}."""
    if counts == "none":
        return {}
    return {int(k): int(v) for k, v in (p.split(":") for p in counts.split(","))}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--probe", required=True)
    ap.add_argument("--run-dir", required=True)
    ap.add_argument("--domain-id", type=int, default=185)
    args = ap.parse_args()
    shutil.rmtree(args.run_dir, ignore_errors=True)
    os.makedirs(args.run_dir)
    sec = os.path.join(args.run_dir, "security")
    subprocess.run([MAKE_SECURITY, "--agents", "5", "--out", sec], check=True, timeout=60)
    forged_config = forge_identity(sec, os.path.join(args.run_dir, "forged"))

    log = lambda name: os.path.join(args.run_dir, name + ".log")
    listen = ["--duration-s", str(LISTEN_S), "listen"]
    secure_listener = start(args.probe, listen, sec, "agent2", args.domain_id, log("listener-agent2"))
    plain_listener = start(args.probe, listen, sec, None, args.domain_id, log("listener-plain"))

    time.sleep(PUBLISH_AFTER_S)
    publish = lambda mid: ["--duration-s", str(PUBLISH_S), "publish", "--mission-id", str(mid)]
    gs = start(args.probe, publish(GS_ID), sec, "groundstation", args.domain_id, log("publisher-gs"))
    plain = start(args.probe, publish(PLAIN_ID), sec, None, args.domain_id, log("publisher-plain"))
    agent = start(args.probe, publish(AGENT_ID), sec, "agent1", args.domain_id, log("publisher-agent1"))
    forged = start(args.probe, publish(FORGED_ID), sec, forged_config, args.domain_id, log("publisher-forged"))
    heartbeat = lambda uav, partition: ["--duration-s", str(PUBLISH_S), "heartbeat", "--uav-id", str(uav),
                                        "--partition-uav", str(partition)]
    hb_own = start(args.probe, heartbeat(1, 1), sec, "agent1", args.domain_id, log("heartbeat-agent1-as-1"))
    hb_claim = start(args.probe, heartbeat(2, 1), sec, "agent1", args.domain_id, log("heartbeat-agent1-as-2"))
    hb_other = start(args.probe, heartbeat(2, 2), sec, "agent1", args.domain_id,
                     log("heartbeat-agent1-in-uav2"))

    timeout_s = LISTEN_S + 30
    r_gs = result(gs, "publisher groundstation", timeout_s)
    r_plain = result(plain, "publisher without credentials", timeout_s)
    r_agent = result(agent, "publisher with agent1's credentials", timeout_s)
    r_forged = result(forged, "publisher with agent1's identity and forged permissions", timeout_s)
    r_hb_own = result(hb_own, "agent1's heartbeats as UAV 1 (partition uav1)", timeout_s)
    r_hb_claim = result(hb_claim, "agent1's heartbeats as UAV 2 (partition uav1)", timeout_s)
    r_hb_other = result(hb_other, "agent1's heartbeats as UAV 2 (partition uav2)", timeout_s)
    r_listen = result(secure_listener, "listener agent2", timeout_s)
    r_open = result(plain_listener, "listener without credentials", timeout_s)

    missions, commands = ids(r_listen["missions"]), ids(r_listen["commands"])
    # Positive control: the legitimate writer reaches the secure listener.
    assert r_gs["mission_writer"] == "created" and r_gs["command_writer"] == "created", r_gs
    assert missions.get(GS_ID, 0) > 0 and commands.get(GS_ID, 0) > 0, \
        f"the ground station's samples did not arrive: {r_listen}"
    # Neither rogue got a single sample through.
    for rogue in (PLAIN_ID, AGENT_ID, FORGED_ID):
        assert rogue not in missions and rogue not in commands, f"mission id {rogue} was accepted: {r_listen}"
    # The unauthenticated publisher never matched a secure reader.
    assert int(r_plain["matched_readers_max"]) <= 1, r_plain  # at most the plain listener
    # Access control refuses the agent's writers outright.
    assert r_agent["mission_writer"].startswith("refused"), r_agent
    assert r_agent["command_writer"].startswith("refused"), r_agent
    # The forged permissions fool only the forger: it creates its writers
    # (so the check above is the remote side's), yet matches no reader.
    assert r_forged["mission_writer"] == "created" and r_forged["command_writer"] == "created", r_forged
    assert int(r_forged["matched_readers_max"]) == 0, r_forged
    # Identity bound to the UAV id: agent1's own heartbeats arrive; as UAV 2
    # they are dropped by the reader (partition uav1) or refused by access
    # control (partition uav2).
    heartbeats = ids(r_listen["heartbeats"])
    assert r_hb_own["writer"] == "created" and heartbeats.get(1, 0) > 0, (r_hb_own, r_listen)
    assert r_hb_claim["writer"] == "created" and int(r_hb_claim["matched_readers_max"]) >= 1, r_hb_claim
    assert 2 not in heartbeats, f"a heartbeat as UAV 2 from agent1's credentials was accepted: {r_listen}"
    assert int(r_listen["heartbeat_rejects"]) > 0, f"the listener dropped none of the claims: {r_listen}"
    assert r_hb_other["writer"].startswith("refused"), r_hb_other
    # The unauthenticated listener sees the unauthenticated publisher (the
    # probe works without security) but nothing from the secure one.
    open_missions = ids(r_open["missions"])
    assert GS_ID not in open_missions and GS_ID not in ids(r_open["commands"]), r_open
    assert open_missions.get(PLAIN_ID, 0) > 0, f"plain probes did not talk to each other: {r_open}"
    print("PASS")


if __name__ == "__main__":
    sys.exit(main())
