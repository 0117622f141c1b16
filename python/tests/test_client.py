"""dtec.client against a running `dtec serve` (build/dtec, or $DTEC_BINARY):
the handshake's configuration hash (dtec.config_hash against the server's
`config_hash=` log line), slots decided within the budgets, a resume, the
refusals (a wrong token, another configuration, a bad report), the replay
of lost reports after the server was killed and restarted from its
checkpoint, a learner's greedy allocation and round statistics, and a SIGTERM that stops the server with exit code 0. Every
wait is bounded: the server's start, each answer (timeout_s), its exit."""
import dataclasses
import re
import signal
import subprocess
import time

import numpy as np
import pytest

import dtec
import dtec.client as client
from conftest import CONFIG

TOKEN = "test-token-0123456789abcdef"
START_S = 30  # the server's start (the port file), at most
ANSWER_S = 20  # any one answer, at most (the deadline of decisions is 0.1 s)


class Server:
    def __init__(self, binary, directory, listen="127.0.0.1:0", sets=(), algorithm="dt-opt",
                 extra=()):
        self.dir = directory
        self.dir.mkdir(parents=True, exist_ok=True)
        (self.dir / "tokens").write_text(f"tenant-a {TOKEN}\n")
        self.log_path = self.dir / "server.log"
        port_file = self.dir / "port"
        if port_file.exists():
            port_file.unlink()
        cmd = [binary, "serve", "--config", CONFIG, "--algorithm", algorithm, "--listen", listen,
               "--state", str(self.dir / "state"), "--tokens", str(self.dir / "tokens"),
               "--port-file", str(port_file)]
        for s in sets:
            cmd += ["--set", s]
        cmd += list(extra)
        with open(self.log_path, "ab") as log:
            self.proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)
        until = time.monotonic() + START_S
        while not (port_file.exists() and port_file.read_text().count("\n") >= 2):
            if self.proc.poll() is not None:
                raise AssertionError(f"dtec serve exited with {self.proc.returncode}:\n{self.log()}")
            if time.monotonic() > until:
                self.kill()
                raise AssertionError(f"dtec serve: no port file in {START_S} s:\n{self.log()}")
            time.sleep(0.05)
        self.port = int(port_file.read_text().split()[0])
        self.address = f"127.0.0.1:{self.port}"

    def log(self):
        return self.log_path.read_text(errors="replace")

    def stop(self, sig=signal.SIGTERM):
        self.proc.send_signal(sig)
        return self.proc.wait(timeout=START_S)

    def kill(self):
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait(timeout=START_S)


@pytest.fixture(scope="module")
def server(dtec_binary, tmp_path_factory):
    s = Server(dtec_binary, tmp_path_factory.mktemp("serve"))
    yield s
    s.kill()


def connect(address, **kw):
    return client.connect(address, kw.pop("token", TOKEN), timeout_s=ANSWER_S, **kw)


def report(s, slot):
    """A valid report of `slot`: every tile at level 1 (SD), all delivered."""
    r = {"slot": slot}
    if slot % s.slots_per_round == 0:
        r["round_attention"] = np.tile([s.tiles, 0, 0], (s.slots_per_round * s.users, 1))
    if slot > 0:
        r["feedback"] = [client.Feedback(shown=[s.tiles, 0, 0], delivered=True, latency_s=0.1,
                                         rate_bps=2e6, channel_gain=1e-6, rate_shortfall=0.0,
                                         cpu_shortfall=0.0) for _ in range(s.users)]
    return r


def check_decision(s, d, slot, explores=False):
    k = s.users
    assert d.slot == slot
    assert d.resolution.shape == (k, 3) and d.resolution.dtype == np.float64
    assert d.bandwidth_hz.shape == (k,) and d.cpu_hz.shape == (k,)
    assert np.all(np.isfinite(d.resolution)) and np.all(d.resolution > 0)
    assert np.all(d.bandwidth_hz >= 0) and np.all(d.cpu_hz >= 0)
    assert d.bandwidth_hz.sum() <= s.bandwidth_budget_hz * (1 + 1e-9)
    assert d.cpu_hz.sum() <= s.cpu_budget_hz * (1 + 1e-9)
    assert isinstance(d.fallback, bool)
    assert 0 <= d.durable_slot <= slot + 1
    # A learner's greedy allocation beside the executed one (dt-opt: none);
    # the statistics of the round that ended at a round's first slot but 0.
    if explores:
        assert d.greedy_resolution.shape == (k, 3) and np.all(d.greedy_resolution > 0)
        assert d.greedy_bandwidth_hz.shape == (k,) and d.greedy_cpu_hz.shape == (k,)
        assert d.greedy_bandwidth_hz.sum() <= s.bandwidth_budget_hz * (1 + 1e-9)
        assert d.greedy_cpu_hz.sum() <= s.cpu_budget_hz * (1 + 1e-9)
    else:
        assert d.greedy_resolution is None and d.greedy_bandwidth_hz is None
    if slot > 0 and slot % s.slots_per_round == 0:
        assert isinstance(d.round_stats, client.RoundStats), d.round_stats
        assert np.isfinite([d.round_stats.critic_loss, d.round_stats.actor_q]).all()
        if not explores:
            assert d.round_stats == client.RoundStats(0.0, 0.0, 0.0, 0), d.round_stats
    else:
        assert d.round_stats is None


def test_the_config_hash_is_the_servers(server):
    m = re.search(r"config_hash=([0-9a-f]{16})\b", server.log())
    assert m, server.log()
    assert dtec.config_hash(CONFIG) == m.group(1)
    assert dtec.config_hash() == m.group(1)  # the packaged paper.toml is configs/paper.toml
    with connect(server.address) as s:
        assert s.config_hash == m.group(1)


def test_slots_are_decided_within_the_budgets_and_the_session_resumes(server):
    with connect(server.address) as s:
        assert (s.users, s.tiles, s.slots_per_round) == (4, 16, 100)
        assert s.bandwidth_budget_hz == 10e6 and s.cpu_budget_hz == 15e9
        w = s.hello()
        assert (w.protocol_version, w.next_slot, w.algorithm) == (1, 0, "dt-opt")
        assert w.slots_per_round == 100 and w.last_decision is None and w.session_id
        assert w.explores is False
        decisions = []
        for slot in range(6):
            d = s.decide(report(s, slot))
            check_decision(s, d, slot)
            decisions.append(d)
        a = decisions[-1].to_allocation()
        assert a.users == 4 and np.array_equal(a.resolution, decisions[-1].resolution)
        assert s.next_slot == 6
        sid = s.session_id
    # Another connection resumes it where it stopped.
    with connect(server.address) as s:
        w = s.hello(sid)
        assert w.session_id == sid and w.next_slot == 6 and s.next_slot == 6
        assert w.last_decision.slot == 5
        np.testing.assert_array_equal(w.last_decision.bandwidth_hz, decisions[-1].bandwidth_hz)
        check_decision(s, s.decide(report(s, 6)), 6)


def test_a_bad_report_is_refused_before_it_is_sent(server):
    with connect(server.address) as s:
        with pytest.raises(RuntimeError, match="hello"):
            s.decide(report(s, 0))
        s.hello()
        with pytest.raises(ValueError, match="expected slot 0, got 1"):
            s.decide(report(s, 1))
        bad = report(s, 0)
        bad["round_attention"][3] = [15, 0, 0]
        with pytest.raises(ValueError, match=r"round_attention\[3\].*N = 16"):
            s.decide(bad)
        with pytest.raises(ValueError, match=r"round_attention: expected integer tile counts of shape \(400, 3\)"):
            s.decide({"slot": 0, "round_attention": np.zeros((4, 3), np.int64)})
        check_decision(s, s.decide(report(s, 0)), 0)  # the stream is still open
        bad = report(s, 1)
        bad["feedback"][2] = dataclasses.replace(bad["feedback"][2], channel_gain=0.0)
        with pytest.raises(ValueError, match=r"feedback\[2\].channel_gain"):
            s.decide(bad)
        check_decision(s, s.decide(report(s, 1)), 1)


def test_a_wrong_token_is_unauthenticated(server):
    with connect(server.address, token="not-a-token-of-the-server") as s:
        with pytest.raises(client.ServeError, match="UNAUTHENTICATED") as e:
            s.hello()
    assert e.value.code.name == "UNAUTHENTICATED"
    assert server.address in str(e.value)


def test_another_configuration_is_refused_with_both_hashes(server):
    with connect(server.address, overrides={"system.penalty_qoe": 3.0}) as s:
        with pytest.raises(client.ServeError, match="FAILED_PRECONDITION") as e:
            s.hello()
        assert s.config_hash in e.value.details and dtec.config_hash() in e.value.details


def test_the_lost_reports_are_sent_again_after_a_restart(dtec_binary, tmp_path):
    # Rounds of 2 slots: a checkpoint at every round's end (durable_slot).
    sets = ["system.slots_per_round=2"]
    srv = Server(dtec_binary, tmp_path, sets=sets)
    try:
        assert re.findall(r"config_hash=([0-9a-f]{16})", srv.log())[-1] == dtec.config_hash(
            overrides=sets)
        with connect(srv.address, overrides=sets) as s:
            s.hello()
            for slot in range(5):
                d = s.decide(report(s, slot))
                check_decision(s, d, slot)
            # SIGKILL: the checkpoint after slot 3's decision (a round's end) is
            # written by the server's writer thread, maybe not yet whole; the
            # server promised only what the last decision names as durable.
            durable = d.durable_slot
            srv.kill()
            with pytest.raises(client.ServeError) as e:
                s.decide(report(s, 5))
            assert e.value.code.name in ("UNAVAILABLE", "CANCELLED", "UNKNOWN"), e.value
            srv = Server(dtec_binary, tmp_path, listen=srv.address, sets=sets)
            w = s.resume()
            assert durable <= w.next_slot <= 4 and s.next_slot == 5  # the lost ones sent again
            check_decision(s, s.decide(report(s, 5)), 5)
            check_decision(s, s.decide(report(s, 6)), 6)
        assert srv.stop() == 0
    finally:
        srv.kill()


def test_a_session_the_server_lost_is_opened_again_and_continues(dtec_binary, tmp_path):
    # The restarted server has none of the session's state (its checkpoints
    # removed: lost before the first was durable), so it answers NOT_FOUND;
    # this client holds every report from slot 0, opens a new session, sends
    # them again, and continues until a checkpoint is named durable (which
    # releases the log's head).
    sets = ["system.slots_per_round=4"]
    srv = Server(dtec_binary, tmp_path, sets=sets)
    try:
        with connect(srv.address, overrides=sets) as s:
            s.hello()
            first = s.session_id
            for slot in range(2):
                check_decision(s, s.decide(report(s, slot)), slot)
            srv.kill()
            # Its checkpoint, or the temporary one being written; on a busy
            # machine the writer may not have started one yet (lost either way).
            for f in (tmp_path / "state").rglob(f"*{first}*"):
                f.unlink()
            srv = Server(dtec_binary, tmp_path, listen=srv.address, sets=sets)
            w = s.resume()
            assert s.session_id != first and w.next_slot == 0 and s.next_slot == 2
            slot, until = 2, time.monotonic() + START_S
            while True:
                d = s.decide(report(s, slot))
                check_decision(s, d, slot)
                slot += 1
                if d.durable_slot >= 4 or time.monotonic() > until:
                    break
                time.sleep(0.01)  # the writer's fsyncs take their time
            assert d.durable_slot >= 4, srv.log()
        assert srv.stop() == 0
    finally:
        srv.kill()


def test_a_learner_sends_its_greedy_allocation_and_round_statistics(dtec_binary, tmp_path):
    sets = ["system.slots_per_round=2"]
    # A deadline the round's training fits in even on a slow machine: no fallback.
    srv = Server(dtec_binary, tmp_path, sets=sets, algorithm="fper-cddpg",
                 extra=["--decision-deadline", "10"])
    try:
        with connect(srv.address, overrides=sets) as s:
            w = s.hello()
            assert w.algorithm == "fper-cddpg" and w.explores is True
            assert w.decision_deadline_s == 10
            for slot in range(5):
                d = s.decide(report(s, slot))
                assert not d.fallback
                check_decision(s, d, slot, explores=True)
        assert srv.stop() == 0
    finally:
        srv.kill()


def test_sigterm_stops_the_server_with_exit_code_0(server):
    assert server.stop(signal.SIGTERM) == 0
    assert "event=stopped" in server.log()
