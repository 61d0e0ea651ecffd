"""QCON networks (Lin 1992, as used by the reference paper): one small network per action.

Each of the four networks maps the sparse binary input vector to one output in (0, 1):
``inputs -> H sigmoid hidden units -> 1 sigmoid output``. Because the inputs are binary and sparse
(about 15 of 88 are 1), a forward pass is a gather-and-sum of weight rows.

The output ``o`` stands for the Q value ``q_lo + q_span * o`` (:func:`q_range`): with the default
``target_map="scale"`` output 0 is the failure value -1 and output 1 the largest value the paper's
rewards allow (0.62 / (1 - gamma) = 1.55), so eq. (1) never asks for an unreachable output; with
``"clip"`` the output is the Q value itself and targets outside [0, 1] are clipped.

The learning step for the chosen action ``a`` in state ``s`` (eq. 1, then one step of
back-propagation on the squared error):

* ``target = r`` on a terminal step (goal, collision, sighting), else
  ``r + gamma * max_b Q(s', b)``;
* ``y = clip(to_output(Q + alpha * (target - Q)), 0, 1)``;
* ``delta = lr * (y - o) * o * (1 - o)``; ``w_out += delta * h``; ``b_out += delta``;
  ``delta_h = delta * w_out_old * h * (1 - h)``; ``b_hidden += delta_h``; and for every active
  input ``i``, ``w_in[i, a] += delta_h``.

Storage (:class:`QconModel`): ``w_in[input, action, hidden]``, ``b_hidden[action, hidden]``,
``w_out[action, hidden]``, ``b_out[action]``, all float32. In memory the hidden axis is padded to
a multiple of 16 (the SIMD width) with inert units (their output weight is 0 and is never
updated), so every row is a whole number of vectors; files hold the unpadded arrays.

The kernels of one network (:func:`forward_one`, :func:`apply_update`) take a view of the
network's slice of each weight row (``w_in[row, o : o + hp]``) before the loop over hidden units:
indexed as ``w_in[row, o + j]`` with the signed offset ``o``, numba's negative-index wraparound
kept LLVM from vectorising the loop (1.9 us against 0.3-0.5 us per call for the update, 207
inputs, 25 active, 64 units). Each weight still gets the same additions in the same order, so
the bytes are the same (tests/test_agent_golden.py). The forward passes then add four rows per
pass over the hidden sums (:func:`_gather`), the same additions in the same order with a quarter
of the loads and stores of the sums.

The sigmoid is computed as ``0.5 + 0.5 * tanh(z / 2)`` with a rational float32 approximation of
tanh (max abs error 1.3e-7 against the exact logistic function) because it vectorises, unlike exp.
"""

from __future__ import annotations

import io
import json
import os
import zipfile
from dataclasses import asdict, dataclass, field
from typing import TYPE_CHECKING, Any

import numba as nb
import numpy as np

import stealthsim
import stealthsim.jitcache  # the package-wide cache key, before any kernel here
from stealthsim.errors import StealthsimError
from stealthsim.io import read_npz as io_read_npz
from stealthsim.io import write_atomic

if TYPE_CHECKING:
    from stealthsim.agent.config import TrainConfig

N_ACTIONS = 4
SIMD = 16
MODEL_FORMAT = "stealthsim-qcon"
MODEL_VERSION = 1

# No fastmath anywhere in the seeded kernels: reassociation lets LLVM sum in an order that depends
# on the machine's vector width, so the same seed would give different models on different x86-64
# machines. The sums that matter are written with a fixed lane layout instead (see _dot).
_JIT = {"cache": True, "error_model": "numpy"}
_TANH_CLAMP = np.float32(7.90531110763549805)


@nb.njit(inline="always", **_JIT)
def sigmoid(z):
    """Logistic function of a float32, vectorisable (rational tanh, Eigen's coefficients)."""
    x = np.float32(0.5) * z
    x = x if x < _TANH_CLAMP else _TANH_CLAMP
    x = x if x > -_TANH_CLAMP else -_TANH_CLAMP
    x2 = x * x
    p = np.float32(-2.76076847742355e-16)
    p = p * x2 + np.float32(2.00018790482477e-13)
    p = p * x2 + np.float32(-8.60467152213735e-11)
    p = p * x2 + np.float32(5.12229709037114e-08)
    p = p * x2 + np.float32(1.48572235717979e-05)
    p = p * x2 + np.float32(6.37261928875436e-04)
    p = p * x2 + np.float32(4.89352455891786e-03)
    p = p * x
    q = np.float32(1.19825839466702e-06)
    q = q * x2 + np.float32(1.18534705686654e-04)
    q = q * x2 + np.float32(2.26843463243900e-03)
    q = q * x2 + np.float32(4.89352518554385e-03)
    return np.float32(0.5) + np.float32(0.5) * (p / q)


@nb.njit(inline="always", **_JIT)
def _dot(hid, w, hp):
    """``sum(hid[j] * w[j] for j < hp)`` in a fixed order, the same bits everywhere.

    ``hp`` is a multiple of :data:`SIMD`. Eight running sums take every eighth term, then they
    are added pairwise in a fixed tree: no reassociation is needed for the compiler to put the
    eight sums in one vector register, and no machine can sum in another order. ``hid`` and
    ``w`` are views that start at the network's first unit, indexed from ``8 * c``: with a
    signed offset in each index (or a stepped range) numba's negative-index wraparound put a
    compare and a select before every load (see the module's note on vectorising).
    """
    s0 = s1 = s2 = s3 = s4 = s5 = s6 = s7 = np.float32(0.0)
    for c in range(hp // 8):
        b = 8 * c
        s0 += hid[b] * w[b]
        s1 += hid[b + 1] * w[b + 1]
        s2 += hid[b + 2] * w[b + 2]
        s3 += hid[b + 3] * w[b + 3]
        s4 += hid[b + 4] * w[b + 4]
        s5 += hid[b + 5] * w[b + 5]
        s6 += hid[b + 6] * w[b + 6]
        s7 += hid[b + 7] * w[b + 7]
    return ((s0 + s4) + (s2 + s6)) + ((s1 + s5) + (s3 + s7))


@nb.njit(inline="always", **_JIT)
def _gather(w_in, o, bias, idx, n, hid):
    """``hid = bias + w_in[idx[0], o:] + w_in[idx[1], o:] + ...`` over ``len(hid)`` columns.

    The rows are added in the order of ``idx``, four of them per pass over ``hid``:
    ``(((h + r0) + r1) + r2) + r3`` is, unit by unit, the same chain of additions as four
    passes of ``h += r``, so the bits are the same, but ``hid`` is loaded and stored once per
    four rows instead of once per row (that store traffic bounded the old loop).
    """
    m = hid.shape[0]
    for j in range(m):
        hid[j] = bias[j]
    k = 0
    while k + 4 <= n:
        r0 = w_in[idx[k], o : o + m]  # views first: see the module's note on vectorising
        r1 = w_in[idx[k + 1], o : o + m]
        r2 = w_in[idx[k + 2], o : o + m]
        r3 = w_in[idx[k + 3], o : o + m]
        for j in range(m):
            hid[j] = hid[j] + r0[j] + r1[j] + r2[j] + r3[j]
        k += 4
    while k < n:
        row = w_in[idx[k], o : o + m]
        for j in range(m):
            hid[j] += row[j]
        k += 1


@nb.njit(**_JIT)
def forward_all(w_in, b_hid, w_out, b_out, idx, n, hid, q):
    """Q of all four actions for the state whose active inputs are ``idx[:n]``.

    ``w_in`` is ``[inputs, 4 * Hp]``, ``b_hid`` and ``w_out`` ``[4 * Hp]``; ``hid`` (``[4 * Hp]``)
    receives the hidden activations and ``q`` (``[4]``) the outputs.
    """
    width = hid.shape[0]
    hp = width // 4
    _gather(w_in, 0, b_hid, idx, n, hid)
    for j in range(width):
        hid[j] = sigmoid(hid[j])
    for a in range(4):
        o = a * hp
        q[a] = sigmoid(b_out[a] + _dot(hid[o : o + hp], w_out[o : o + hp], hp))


@nb.njit(**_JIT)
def forward_one(w_in, b_hid, w_out, b_out, a, idx, n, hid):
    """Q of action ``a`` only; ``hid`` (``[Hp]``) receives that network's hidden activations."""
    hp = hid.shape[0]
    o = a * hp
    _gather(w_in, o, b_hid[o : o + hp], idx, n, hid)
    for j in range(hp):
        hid[j] = sigmoid(hid[j])
    return sigmoid(b_out[a] + _dot(hid, w_out[o : o + hp], hp))


@nb.njit(**_JIT)
def td_delta(q, target, alpha, lr, q_lo, q_span):
    """Output error signal of one update: ``lr * (y - q) * q * (1 - q)``.

    ``q`` is the network output, standing for the value ``q_lo + q_span * q``; ``target`` is
    ``r`` or ``r + gamma * max Q'`` in value units. Eq. (1) gives the new value, which is mapped
    back to the output scale and clipped into [0, 1] as ``y``.
    """
    value = q_lo + q_span * q
    y = (value + alpha * (target - value) - q_lo) / q_span
    if y < 0.0:
        y = 0.0
    elif y > 1.0:
        y = 1.0
    return np.float32(lr * (y - q) * q * (1.0 - q))


@nb.njit(**_JIT)
def apply_update(w_in, b_hid, w_out, b_out, w_out_old, mask, a, idx, n, hid, delta):
    """Back-propagate ``delta`` through network ``a`` at state ``idx[:n]`` (activations ``hid``).

    ``w_out_old`` is the output layer the activations were computed with (a copy, so that several
    agents' updates in one batched step all use the same weights).
    """
    hp = hid.shape[0]
    o = a * hp
    out, out_old, bias = w_out[o : o + hp], w_out_old[o : o + hp], b_hid[o : o + hp]
    for j in range(hp):
        hj = hid[j]
        dh = delta * out_old[j] * hj * (np.float32(1.0) - hj)
        out[j] += delta * hj * mask[j]
        bias[j] += dh
        hid[j] = dh  # reuse the buffer for the hidden error
    for k in range(n):
        row = w_in[idx[k], o : o + hp]  # a view first: see the module's note on vectorising
        for j in range(hp):
            row[j] += hid[j]
    b_out[a] += delta


@nb.njit(**_JIT)
def greedy(q):
    """Index of the largest of four Q values (eq. 3); ties go to the lowest action index."""
    best = 0
    for a in range(1, 4):
        if q[a] > q[best]:
            best = a
    return best


def padded_hidden(hidden: int) -> int:
    """``hidden`` rounded up to a multiple of :data:`SIMD` (the kernels' padded width)."""
    return -(-hidden // SIMD) * SIMD


#: Fields added after the golden hashes were pinned: left out of ``meta`` while at their
#: default (off), so models that do not use them keep their bytes; loading fills the default.
_OMIT_AT_DEFAULT = {
    "patience": 0,
    "soon_position": False,
    "level_replay": False,
    "level_episodes": 0,
    "level_beta": 0.3,
    "level_rho": 0.3,
    "level_score_every": 50,
    "level_score": "failure",
    "level_fixed": 0,
    "demo_passes": 0,
    "demo_phases": 1,
}


def _stored_config(config: Any) -> dict[str, Any]:
    """The configuration as ``model.npz`` stores it (:data:`_OMIT_AT_DEFAULT` left out)."""
    values = asdict(config)
    for name, default in _OMIT_AT_DEFAULT.items():
        if values.get(name) == default:
            del values[name]
    return values


@dataclass(eq=False)
class QconModel:
    """Four QCON networks plus the configuration that trained them.

    Attributes
    ----------
    w_in : float32 [inputs, 4, H]
        Input-to-hidden weights, by input, action and hidden unit.
    b_hidden, w_out : float32 [4, H]
        Hidden biases and hidden-to-output weights, by action.
    b_out : float32 [4]
        Output biases.
    config : TrainConfig
        The training configuration (view and orientation define the inputs).
    info : dict
        Training levels, epochs done, stealthsim version.
    history : list of dict
        The training log (one row per epoch and level); not stored in ``model.npz``.
    """

    w_in: np.ndarray
    b_hidden: np.ndarray
    w_out: np.ndarray
    b_out: np.ndarray
    config: TrainConfig
    info: dict[str, Any] = field(default_factory=dict)
    history: list[dict[str, Any]] = field(default_factory=list)

    @property
    def hidden(self) -> int:
        """Hidden units per action network."""
        return int(self.w_out.shape[1])

    @property
    def n_inputs(self) -> int:
        """Number of binary inputs (sensor features)."""
        return int(self.w_in.shape[0])

    @classmethod
    def initial(cls, config: TrainConfig, rng: np.random.Generator) -> QconModel:
        """Fresh networks: weights uniform in +-``config.init_scale``, biases 0."""
        n, h, s = config.inputs, config.hidden, config.init_scale
        w_in = rng.uniform(-s, s, size=(n, N_ACTIONS, h)).astype(np.float32)
        w_out = rng.uniform(-s, s, size=(N_ACTIONS, h)).astype(np.float32)
        zeros = np.zeros((N_ACTIONS, h), np.float32)
        return cls(w_in, zeros, w_out, np.zeros(N_ACTIONS, np.float32), config)

    # -- the padded in-memory form used by the kernels -----------------------------------------
    def packed(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(w_in [inputs, 4*Hp], b_hid [4*Hp], w_out [4*Hp], b_out [4], mask [Hp]) copies."""
        h = self.hidden
        hp = padded_hidden(h)
        w_in = np.zeros((self.n_inputs, N_ACTIONS, hp), np.float32)
        w_in[:, :, :h] = self.w_in
        b_hid = np.zeros((N_ACTIONS, hp), np.float32)
        b_hid[:, :h] = self.b_hidden
        w_out = np.zeros((N_ACTIONS, hp), np.float32)
        w_out[:, :h] = self.w_out
        mask = np.zeros(hp, np.float32)
        mask[:h] = 1.0
        return (
            w_in.reshape(self.n_inputs, -1),
            b_hid.reshape(-1),
            w_out.reshape(-1),
            self.b_out.astype(np.float32).copy(),
            mask,
        )

    def unpack(
        self, w_in: np.ndarray, b_hid: np.ndarray, w_out: np.ndarray, b_out: np.ndarray
    ) -> None:
        """Copy kernel arrays (padded form) back into this model."""
        h = self.hidden
        self.w_in = w_in.reshape(self.n_inputs, N_ACTIONS, -1)[:, :, :h].copy()
        self.b_hidden = b_hid.reshape(N_ACTIONS, -1)[:, :h].copy()
        self.w_out = w_out.reshape(N_ACTIONS, -1)[:, :h].copy()
        self.b_out = b_out.copy()

    def q_values(self, active: np.ndarray) -> np.ndarray:
        """Q of the four actions (float32 [4]) for a state given by its active input indices."""
        w_in, b_hid, w_out, b_out, mask = self.packed()
        idx = np.ascontiguousarray(active, dtype=np.int32)
        hid = np.zeros(w_out.shape[0], np.float32)
        q = np.zeros(N_ACTIONS, np.float32)
        forward_all(w_in, b_hid, w_out, b_out, idx, len(idx), hid, q)
        return q

    # -- files ---------------------------------------------------------------------------------
    def arrays(self) -> dict[str, np.ndarray]:
        """The arrays of ``model.npz``: the four weight arrays (float32) and ``meta`` (JSON).

        ``meta`` holds the format, its version, the stealthsim version, the configuration and
        ``info``; the training ``history`` is not stored.
        """
        meta = {
            "format": MODEL_FORMAT,
            "version": MODEL_VERSION,
            "stealthsim": stealthsim.__version__,
            "config": _stored_config(self.config),
            "info": self.info,
        }
        return {
            "w_in": self.w_in.astype(np.float32),
            "b_hidden": self.b_hidden.astype(np.float32),
            "w_out": self.w_out.astype(np.float32),
            "b_out": self.b_out.astype(np.float32),
            "meta": np.array(json.dumps(meta, sort_keys=True)),
        }

    def save(self, path: str | os.PathLike[str]) -> None:
        """Write ``model.npz`` atomically; the same model always gives the same bytes."""
        write_npz(path, self.arrays())

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> QconModel:
        """Read a model (or a checkpoint); a wrong or damaged file raises StealthsimError."""
        arrays = read_npz(path)
        return cls.from_arrays(arrays, str(path))

    @classmethod
    def from_arrays(cls, arrays: dict[str, np.ndarray], source: str) -> QconModel:
        """Rebuild a model from the arrays of :meth:`arrays`, checking each of them.

        Parameters
        ----------
        arrays
            The members of a ``model.npz`` (as :func:`read_npz` gives them).
        source
            Where they came from, for the error messages.

        Raises
        ------
        StealthsimError
            When the metadata is missing, unreadable or of another format or version, the
            configuration is invalid, or a weight array is missing, of the wrong shape or not
            finite.
        """
        from stealthsim.agent.config import TrainConfig

        bad = f"{source}: not a stealthsim QCON model"
        if "meta" not in arrays:
            raise StealthsimError(f"{bad} (no metadata)")
        try:
            meta = json.loads(str(arrays["meta"]))
        except (ValueError, TypeError, RecursionError) as exc:  # Recursion: nested thousands deep
            raise StealthsimError(f"{bad} (unreadable metadata)") from exc
        if not isinstance(meta, dict) or meta.get("format") != MODEL_FORMAT:
            raise StealthsimError(bad)
        if meta.get("version") != MODEL_VERSION:
            raise StealthsimError(
                f"{source}: QCON model format {meta.get('version')} is not "
                f"supported (this stealthsim reads {MODEL_VERSION})"
            )
        try:
            config = TrainConfig(**meta["config"])
            config.validate()
        except (TypeError, KeyError, OverflowError) as exc:  # Overflow: an integer of 400 digits
            raise StealthsimError(f"{bad} (bad configuration: {exc})") from exc
        except StealthsimError as exc:  # the message names the field, not the file
            raise StealthsimError(f"{source}: {exc}") from exc
        if not isinstance(meta.get("info", {}), dict):
            raise StealthsimError(f"{bad} ('info' is not an object)")
        for name in ("w_in", "b_hidden", "w_out", "b_out"):
            if name not in arrays:
                raise StealthsimError(f"{bad} (missing {name})")
            if arrays[name].dtype.kind not in "fiu":  # text, complex, records: no weights
                raise StealthsimError(f"{bad} ({name} holds {arrays[name].dtype}, not numbers)")
        with np.errstate(over="ignore", invalid="ignore"):  # too large for float32: inf, below
            w_in = np.asarray(arrays["w_in"], np.float32)
            b_hidden = np.asarray(arrays["b_hidden"], np.float32)
            w_out = np.asarray(arrays["w_out"], np.float32)
            b_out = np.asarray(arrays["b_out"], np.float32)
        h = config.hidden
        expect = {
            "w_in": (config.inputs, N_ACTIONS, h),
            "b_hidden": (N_ACTIONS, h),
            "w_out": (N_ACTIONS, h),
            "b_out": (N_ACTIONS,),
        }
        for name, arr in zip(expect, (w_in, b_hidden, w_out, b_out), strict=True):
            if arr.shape != expect[name]:
                raise StealthsimError(
                    f"{bad} ({name} has shape {arr.shape}, expected {expect[name]})"
                )
            if not np.all(np.isfinite(arr)):
                raise StealthsimError(f"{bad} ({name} holds non-finite values)")
        return cls(w_in, b_hidden, w_out, b_out, config, dict(meta.get("info", {})))


# -- reproducible .npz files -------------------------------------------------------------------
def write_npz(path: str | os.PathLike[str], arrays: dict[str, np.ndarray]) -> None:
    """Write an ``.npz`` with fixed timestamps and no compression (byte-reproducible).

    ``numpy.savez`` stamps each member with the current time, so two saves of the same arrays
    differ; this writes the same layout with a constant date. Members are stored, not deflated:
    deflate's output depends on the zlib build (zlib, zlib-ng), and the file's bytes are what
    the golden tests pin on every machine.
    """

    def _write(fh: Any) -> None:
        with zipfile.ZipFile(fh, "w", compression=zipfile.ZIP_STORED) as zf:
            for name, arr in arrays.items():
                info = zipfile.ZipInfo(f"{name}.npy", date_time=(1980, 1, 1, 0, 0, 0))
                info.compress_type = zipfile.ZIP_STORED
                buf = io.BytesIO()
                np.lib.format.write_array(buf, np.asanyarray(arr), allow_pickle=False)
                zf.writestr(info, buf.getvalue())

    write_atomic(path, _write)


#: The members of a model (and, with ``train_state``, of a checkpoint): no other is ever read.
MODEL_MEMBERS = frozenset({"w_in", "b_hidden", "w_out", "b_out", "meta", "train_state"})
#: Largest model member read (bytes): the largest network (4,096 hidden units) needs ~10 MB, a
#: checkpoint's history a few MB more; a larger member is no model.
MAX_MODEL_MEMBER_BYTES = 256 << 20


def read_npz(path: str | os.PathLike[str]) -> dict[str, np.ndarray]:
    """The arrays of a model or checkpoint ``.npz``; bad files raise StealthsimError.

    Only :data:`MODEL_MEMBERS` are read, each of at most :data:`MAX_MODEL_MEMBER_BYTES`: an
    archive with an extra 3 GiB member costs what the model costs.
    """
    return io_read_npz(
        path, "a stealthsim QCON model", MODEL_MEMBERS, max_bytes=MAX_MODEL_MEMBER_BYTES
    )
