"""dtec.client: a client of `dtec serve` (docs/serve.md) over its gRPC
protocol, proto/dtec/v1/edge.proto (docs/python.md, "The service's Python
client").

    with dtec.client.connect("127.0.0.1:50051", token) as s:
        welcome = s.hello()
        decision = s.decide({"slot": 0, "round_attention": counts})

One Session is one cell (the configuration's K users) and one stream at a
time: hello() opens it with the handshake, then decide() sends one slot's
report and returns that slot's decision. The configuration must be the
server's: the handshake compares its hash (dtec.config_hash). On loopback
the channel has local credentials, elsewhere TLS (tls_ca). A status other
than OK is a ServeError naming the code and the server's message; the
stream is then closed, and hello(session.session_id) resumes the session:
the reports the server lost in a restart are sent again from the session's
log (kept from the last decision's durable_slot on), and the next decide()
sends the report that failed, as the C++ client `dtec headsets` does. A
Session is not thread-safe.
"""
from __future__ import annotations

import collections
import dataclasses
import os
import queue
import threading
from typing import Any, Mapping, Optional, Sequence, Union

import grpc
import numpy as np

from . import DEFAULT_CONFIG, Allocation, Overrides, _dtec, _overrides, config_hash
from ._checks import _int_rows, _number
from .v1 import edge_pb2, edge_pb2_grpc

__all__ = ["PROTOCOL_VERSION", "Decision", "Feedback", "Report", "RoundStats", "ServeError",
           "Session", "Welcome", "config_hash", "connect"]

PROTOCOL_VERSION = 1

_FEEDBACK_KEYS = ("shown", "delivered", "latency_s", "rate_bps", "channel_gain",
                  "rate_shortfall", "cpu_shortfall")


class ServeError(RuntimeError):
    """A call ended with a gRPC status other than OK: `code` (a
    grpc.StatusCode) and `details` (the server's message)."""

    def __init__(self, code: grpc.StatusCode, details: str, address: str = ""):
        self.code = code
        self.details = details
        name = getattr(code, "name", str(code))
        super().__init__(f"{address}: {name}: {details}" if address else f"{name}: {details}")


@dataclasses.dataclass(frozen=True)
class Feedback:
    """What one user's headset measured of the previous slot (UserFeedback).
    shown: the (SD, HD, UHD) tile counts of that slot's field of view,
    summing to N; latency_s may be math.inf (never arrived)."""

    shown: Sequence[int]
    delivered: bool
    latency_s: float
    rate_bps: float
    channel_gain: float
    rate_shortfall: float = 0.0
    cpu_shortfall: float = 0.0


@dataclasses.dataclass
class Report:
    """One slot's report (SlotReport). round_attention: at a round's first
    slot (slot % slots_per_round == 0) an int array of shape
    (slots_per_round * K, 3), row [slot in round * K + k] = (SD, HD, UHD)
    counts (the counts form: this client does not send gaze samples); else
    None. feedback: None at slot 0, else the previous slot's,
    K Feedback objects (or dicts with their keys) or one dict of arrays
    (shown (K, 3), the others (K,))."""

    slot: int
    round_attention: Any = None
    feedback: Any = None


@dataclasses.dataclass(frozen=True)
class RoundStats:
    """What the controller learned in the round that ended (zeros for one
    that does not train): mean critic loss, mean |TD error| and mean
    Q(s, mu(s)) of the round's gradient updates, and their number."""

    critic_loss: float
    mean_abs_td: float
    actor_q: float
    updates: int


@dataclasses.dataclass(frozen=True)
class Decision:
    """One slot's allocation: resolution (K, 3) = r_{k,1..3}, bandwidth_hz
    (K,) = B_k, cpu_hz (K,) = f_k (float64 arrays); fallback: the 2K
    fallback (the controller missed its deadline); durable_slot: the server's
    last checkpoint waits for this slot's report. A controller that explores
    (Welcome.explores) adds its greedy allocation (greedy_resolution,
    greedy_bandwidth_hz, greedy_cpu_hz; else None); round_stats: at a
    round's first slot, the round that ended (else None)."""

    slot: int
    resolution: np.ndarray
    bandwidth_hz: np.ndarray
    cpu_hz: np.ndarray
    fallback: bool
    durable_slot: int
    greedy_resolution: Optional[np.ndarray] = None
    greedy_bandwidth_hz: Optional[np.ndarray] = None
    greedy_cpu_hz: Optional[np.ndarray] = None
    round_stats: Optional[RoundStats] = None

    @property
    def users(self) -> int:
        return int(self.bandwidth_hz.shape[0])

    def to_allocation(self) -> Allocation:
        """As a dtec.Allocation, e.g. for Env.step_allocation."""
        a = Allocation(self.users)
        a.resolution = self.resolution
        a.bandwidth_hz = self.bandwidth_hz.tolist()
        a.cpu_hz = self.cpu_hz.tolist()
        return a


@dataclasses.dataclass(frozen=True)
class Welcome:
    """The server's answer to hello(): next_slot is the slot whose report it
    expects next (after a resume, the session has sent again what the
    server had lost, and Session.next_slot is the slot to report);
    last_decision the decision of next_slot - 1 (None before slot 0's);
    explores: the controller explores (a learner), its decisions carry
    the greedy allocation."""

    session_id: str
    next_slot: int
    decision_deadline_s: float
    slots_per_round: int
    algorithm: str
    protocol_version: int
    last_decision: Optional[Decision]
    explores: bool = False


def _is_loopback(address: str) -> bool:
    host = address.rpartition(":")[0] if ":" in address else address
    return host in ("localhost", "[::1]", "::1") or host.startswith("127.")


def _read(path: Optional[str]) -> Optional[bytes]:
    if path is None:
        return None
    with open(os.fspath(path), "rb") as f:
        return f.read()


def connect(address: str, token: str, *, config_path: Optional[str] = None,
            overrides: Overrides = None, tls_ca: Optional[str] = None,
            tls_cert: Optional[str] = None, tls_key: Optional[str] = None,
            server_name: Optional[str] = None, timeout_s: float = 5.0) -> "Session":
    """A Session with the server at `address` ("host:port"), authenticated
    by the bearer `token` (a line of the server's --tokens file).

    config_path (default dtec.DEFAULT_CONFIG, the packaged paper.toml) and
    overrides ("section.key=value" strings or a dict, as --set) must give
    the server's configuration. tls_ca: the CA of the server's certificate
    (PEM file): TLS, required off loopback; tls_cert and tls_key: a client
    certificate for mutual TLS; server_name: the name to check in the
    server's certificate. timeout_s: the longest wait for any answer.
    Nothing is sent before hello()."""
    if not isinstance(token, str) or not token.strip():
        raise ValueError("token: expected a non-empty string")
    if (tls_cert is None) != (tls_key is None):
        raise ValueError("tls_cert and tls_key: give both or neither")
    if not timeout_s > 0:
        raise ValueError(f"timeout_s: expected a number > 0, got {timeout_s!r}")
    options = [("grpc.max_receive_message_length", 1 << 20),
               ("grpc.keepalive_time_ms", 10000), ("grpc.keepalive_timeout_ms", 5000)]
    if tls_ca is not None:
        credentials = grpc.ssl_channel_credentials(
            root_certificates=_read(tls_ca), private_key=_read(tls_key),
            certificate_chain=_read(tls_cert))
        if server_name:
            options.append(("grpc.ssl_target_name_override", server_name))
    elif _is_loopback(address):
        credentials = grpc.local_channel_credentials(grpc.LocalConnectionType.LOCAL_TCP)
    else:
        raise ValueError(f"address {address}: not a loopback address, so TLS is required (tls_ca)")
    shape = _dtec._session_shape(os.fspath(config_path or DEFAULT_CONFIG), _overrides(overrides))
    channel = grpc.secure_channel(address, credentials, options=options)
    return Session(address, channel, token.strip(), shape, float(timeout_s))


class _Stream:
    """One Session call: messages out through a queue, answers read one at a
    time, each within a timeout (past it the call is cancelled)."""

    def __init__(self, stub: edge_pb2_grpc.EdgeControllerStub, metadata, address: str):
        self._requests: queue.SimpleQueue = queue.SimpleQueue()
        self._call = stub.Session(iter(self._requests.get, None), metadata=metadata)
        self._address = address
        self._expired = False

    def _expire(self) -> None:
        self._expired = True
        self._call.cancel()

    def exchange(self, message: edge_pb2.ClientMessage, timeout_s: float) -> edge_pb2.ServerMessage:
        self._requests.put(message)
        timer = threading.Timer(timeout_s, self._expire)
        timer.daemon = True
        timer.start()
        try:
            return next(self._call)
        except grpc.RpcError as e:
            if self._expired:
                raise ServeError(grpc.StatusCode.DEADLINE_EXCEEDED,
                                 f"no answer within {timeout_s} s (timeout_s)", self._address) from None
            code = e.code() if hasattr(e, "code") else grpc.StatusCode.UNKNOWN
            details = e.details() if hasattr(e, "details") else str(e)
            raise ServeError(code, details or "", self._address) from None
        except StopIteration:
            raise ServeError(self._call.code(), "the server ended the stream without an answer",
                             self._address) from None
        finally:
            timer.cancel()

    def close(self) -> None:
        """Half-closes (the server ends the call with OK), then cancels what
        is left after a second."""
        self._requests.put(None)
        done = threading.Event()
        self._call.add_done_callback(lambda _: done.set())
        if not done.wait(1.0):
            self._call.cancel()


def _feedback_columns(fb: Any, users: int) -> dict:
    """The feedback as columns: shown (K, 3), the others (K,)."""
    if isinstance(fb, Mapping):
        cols = {k: fb[k] for k in _FEEDBACK_KEYS if k in fb}
    else:
        rows = list(fb)
        if len(rows) != users:
            raise ValueError(f"feedback: expected {users} entries (K), got {len(rows)}")
        rows = [dataclasses.asdict(r) if isinstance(r, Feedback) else dict(r) for r in rows]
        cols = {k: [r[k] for r in rows] for k in _FEEDBACK_KEYS if all(k in r for r in rows)}
    missing = [k for k in _FEEDBACK_KEYS[:5] if k not in cols]
    if missing:
        raise ValueError(f"feedback: missing {', '.join(missing)}")
    for k in _FEEDBACK_KEYS[1:]:
        if k not in cols:
            cols[k] = [0.0] * users
        if len(cols[k]) != users:
            raise ValueError(f"feedback.{k}: expected {users} values (K), got {len(cols[k])}")
    return cols


def _shares(users_field, users: int, slot: int, name: str):
    """(resolution (K, 3), bandwidth_hz (K,), cpu_hz (K,)) of repeated UserAllocation."""
    if len(users_field) != users:
        raise RuntimeError(f"the server's decision of slot {slot}: {len(users_field)} {name}, "
                           f"expected K = {users}")
    res = np.array([[u.resolution_sd, u.resolution_hd, u.resolution_uhd] for u in users_field],
                   dtype=np.float64).reshape(users, 3)
    return (res, np.array([u.bandwidth_hz for u in users_field], dtype=np.float64),
            np.array([u.cpu_hz for u in users_field], dtype=np.float64))


def _decision(m: edge_pb2.Decision, users: int) -> Decision:
    res, b, f = _shares(m.users, users, m.slot, "users")
    greedy = _shares(m.greedy, users, m.slot, "greedy") if len(m.greedy) else (None, None, None)
    st = m.round_stats
    stats = RoundStats(float(st.critic_loss), float(st.mean_abs_td), float(st.actor_q),
                       int(st.updates)) if m.HasField("round_stats") else None
    return Decision(slot=int(m.slot), resolution=res, bandwidth_hz=b, cpu_hz=f,
                    fallback=bool(m.fallback), durable_slot=int(m.durable_slot),
                    greedy_resolution=greedy[0], greedy_bandwidth_hz=greedy[1],
                    greedy_cpu_hz=greedy[2], round_stats=stats)


class Session:
    """A cell's session with `dtec serve` (made by connect()). Attributes:
    address, users (K), slots_per_round, tiles (N), bandwidth_budget_hz
    and cpu_budget_hz (B_max, f_max for K), config_hash; session_id and
    next_slot (the slot decide() expects) once hello() answered."""

    def __init__(self, address: str, channel: grpc.Channel, token: str, shape: Mapping,
                 timeout_s: float):
        self.address = address
        self.users = int(shape["users"])
        self.slots_per_round = int(shape["slots_per_round"])
        self.tiles = int(shape["tiles"])
        self.bandwidth_budget_hz = float(shape["bandwidth_budget_hz"])
        self.cpu_budget_hz = float(shape["cpu_budget_hz"])
        self.config_hash = str(shape["config_hash"])
        self.timeout_s = timeout_s
        self.session_id: Optional[str] = None
        self.next_slot: Optional[int] = None
        self._channel = channel
        self._stub = edge_pb2_grpc.EdgeControllerStub(channel)
        self._metadata = (("authorization", f"Bearer {token}"),)
        self._stream: Optional[_Stream] = None
        self._log: collections.deque = collections.deque()  # SlotReport messages
        self._pending: Optional[edge_pb2.Decision] = None

    def __enter__(self) -> "Session":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        """Ends the stream (the session stays on the server, resumable) and
        the channel."""
        self._drop_stream()
        self._channel.close()

    def _drop_stream(self) -> None:
        if self._stream is not None:
            stream, self._stream = self._stream, None
            stream.close()

    def hello(self, session_id: Optional[str] = None) -> Welcome:
        """Opens a stream with the handshake: a new session (session_id None)
        or a resumed one (this tenant's). Refusals raise ServeError:
        FAILED_PRECONDITION (another configuration, protocol or K),
        UNAUTHENTICATED (the token), NOT_FOUND (no such session)."""
        self._drop_stream()
        stream = _Stream(self._stub, self._metadata, self.address)
        out = edge_pb2.ClientMessage()
        out.hello.protocol_version = PROTOCOL_VERSION
        out.hello.config_hash = self.config_hash
        out.hello.users = self.users
        out.hello.session_id = session_id or ""
        try:
            answer = stream.exchange(out, self.timeout_s)
            if not answer.HasField("welcome"):
                raise RuntimeError(f"{self.address}: the server answered the Hello without a Welcome")
            w = answer.welcome
            if w.slots_per_round != self.slots_per_round:
                raise RuntimeError(f"{self.address}: the server's slots_per_round is "
                                   f"{w.slots_per_round}, this configuration's {self.slots_per_round}")
            own = session_id is not None and session_id == self.session_id and self.next_slot is not None
            if own:
                self._catch_up(stream, w)
            else:
                self._log.clear()
                self._pending = None
                self.next_slot = int(w.next_slot)
        except BaseException:
            stream.close()
            raise
        self._stream = stream
        self.session_id = w.session_id
        last = _decision(w.last_decision, self.users) if w.HasField("last_decision") else None
        return Welcome(session_id=w.session_id, next_slot=int(w.next_slot),
                       decision_deadline_s=float(w.decision_deadline_s),
                       slots_per_round=int(w.slots_per_round), algorithm=w.algorithm,
                       protocol_version=int(w.protocol_version), last_decision=last,
                       explores=bool(w.explores))

    def resume(self) -> Welcome:
        """hello(self.session_id): after a ServeError, or to move the session
        onto a new stream. A server that lost the session before its first
        checkpoint answers NOT_FOUND; if this client still holds every report
        from slot 0 (nothing was durable), it opens a new session and sends
        them all again, which gives the same decisions (as dtec headsets does)."""
        if self.session_id is None:
            raise RuntimeError("resume: no session yet (call hello())")
        try:
            return self.hello(self.session_id)
        except ServeError as e:
            if e.code.name != "NOT_FOUND" or not self._log or self._log[0].slot != 0:
                raise
        log, mine = collections.deque(self._log), self.next_slot  # hello() clears _log
        w = self.hello()
        self._send_again(self._stream, w.session_id, [r for r in log if r.slot < mine])
        self._log, self.next_slot = log, mine
        return w

    def _send_again(self, stream: _Stream, session_id: str, reports) -> None:
        for r in reports:
            answer = stream.exchange(edge_pb2.ClientMessage(report=r), self.timeout_s)
            if not answer.HasField("decision") or answer.decision.slot != r.slot:
                raise RuntimeError(f"session {session_id}: no decision of slot {r.slot} when sending it again")

    def _catch_up(self, stream: _Stream, w: edge_pb2.Welcome) -> None:
        """The resumed server's next slot against this client's: sends again
        what it lost, or keeps the decision it had already made."""
        mine, theirs = self.next_slot, int(w.next_slot)
        self._pending = None
        if theirs == mine + 1 and w.HasField("last_decision") and self._log and \
                self._log[-1].slot == mine:
            self._pending = w.last_decision  # it decided the report that failed
            return
        first = self._log[0].slot if self._log else mine
        if theirs > mine or theirs < first:
            raise RuntimeError(f"session {w.session_id}: the server continues from slot {theirs}, "
                               f"this client is at slot {mine} and keeps its reports from slot {first}")
        self._send_again(stream, w.session_id, [r for r in self._log if theirs <= r.slot < mine])

    def _encode(self, report: Union[Report, Mapping]) -> edge_pb2.SlotReport:
        if isinstance(report, Report):
            slot, attention, feedback = report.slot, report.round_attention, report.feedback
        elif isinstance(report, Mapping):
            unknown = set(report) - {"slot", "round_attention", "feedback"}
            if unknown:
                raise ValueError(f"report: unknown keys {sorted(unknown)}")
            slot, attention, feedback = report["slot"], report.get("round_attention"), report.get("feedback")
        else:
            raise ValueError(f"report: expected a dtec.client.Report or a dict, got {type(report).__name__}")
        slot = int(slot)
        if slot != self.next_slot:
            raise ValueError(f"report.slot: expected slot {self.next_slot}, got {slot}")
        m = edge_pb2.SlotReport(slot=slot)
        k = self.users
        if slot % self.slots_per_round == 0:
            if attention is None:
                raise ValueError(f"report.round_attention: slot {slot} starts a round: expected "
                                 f"({self.slots_per_round * k}, 3) tile counts")
            for sd, hd, uhd in _int_rows(attention, self.slots_per_round * k, "round_attention",
                                         self.tiles).tolist():
                m.round_attention.add(sd=sd, hd=hd, uhd=uhd)
        elif attention is not None and len(attention) > 0:
            raise ValueError(f"report.round_attention: slot {slot} does not start a round: expected None")
        if slot == 0:
            if feedback is not None and len(feedback) > 0:
                raise ValueError("report.feedback: expected None at slot 0")
            return m
        if feedback is None:
            raise ValueError(f"report.feedback: expected the feedback of slot {slot - 1} ({k} users)")
        c = _feedback_columns(feedback, k)
        shown = _int_rows(c["shown"], k, "feedback.shown", self.tiles).tolist()
        for i in range(k):
            f = m.feedback.add()
            f.shown.sd, f.shown.hd, f.shown.uhd = shown[i]
            f.delivered = bool(c["delivered"][i])
            f.latency_s = _number(c["latency_s"][i], f"feedback[{i}].latency_s", inf_ok=True)
            f.rate_bps = _number(c["rate_bps"][i], f"feedback[{i}].rate_bps")
            f.channel_gain = _number(c["channel_gain"][i], f"feedback[{i}].channel_gain",
                                     positive=True)
            f.rate_shortfall = _number(c["rate_shortfall"][i], f"feedback[{i}].rate_shortfall", 1)
            f.cpu_shortfall = _number(c["cpu_shortfall"][i], f"feedback[{i}].cpu_shortfall", 1)
        return m

    def decide(self, report: Union[Report, Mapping]) -> Decision:
        """The decision of report's slot (which must be next_slot). A bad
        report raises ValueError before anything is sent; a ServeError
        closes the stream (resume() and send the same report again)."""
        if self._stream is None:
            raise RuntimeError("decide: no stream (call hello(), or resume() after an error)")
        m = self._encode(report)
        if self._log and self._log[-1].slot == m.slot:
            self._log[-1] = m  # the report of a decide that failed, sent again
        else:
            self._log.append(m)
        if self._pending is not None and self._pending.slot == m.slot:
            d, self._pending = self._pending, None
        else:
            try:
                answer = self._stream.exchange(edge_pb2.ClientMessage(report=m), self.timeout_s)
            except ServeError:
                self._drop_stream()
                raise
            if not answer.HasField("decision") or answer.decision.slot != m.slot:
                self._drop_stream()
                raise RuntimeError(f"{self.address}: no decision of slot {m.slot} in the answer")
            d = answer.decision
        decision = _decision(d, self.users)
        self.next_slot = m.slot + 1
        while self._log and self._log[0].slot < decision.durable_slot:
            self._log.popleft()
        return decision
