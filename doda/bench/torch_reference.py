#!/usr/bin/python3
"""PyTorch reference of the D2MAV-A network (doda/nn/architecture.h, network.cc).

Loads a model file written by doda/nn/model_file.cc, rebuilds the same network
in float32 PyTorch and times a plain forward pass and three ways of running a
DA+DO decision (5 disturbed states x 5 MC-dropout passes), single-threaded.
decision_bench.cc runs this and reads the last JSON line.

  torch_reference.py --model PATH --intruders K [--reps N] [--check-input JSON]
"""

import argparse
import json
import os
import re
import struct
import sys
import time
import zlib

try:
    import numpy as np
    import torch
    import torch.nn.functional as F
    from torch import nn
except ImportError:
    # torch comes from Debian's python3-torch; a pyenv/venv python3 earlier on
    # PATH cannot see it, so fall back to the system interpreter once.
    if sys.executable != "/usr/bin/python3" and os.path.exists("/usr/bin/python3"):
        os.execv("/usr/bin/python3", ["/usr/bin/python3"] + sys.argv)
    raise

MAGIC = b"ATCD2MAV"
FORMAT_VERSION = 1
ARCHITECTURE = "d2mav-a own5-int7-embed128-attn128-trunk2x256-dropout-policy3-value1"
OWN_IN, INTRUDER_IN, EMBED, TRUNK, ACTIONS = 5, 7, 128, 256, 3
LEAK = 0.2
# (name, rows, cols) in the order of the Tensor enum: the flat vector's layout.
SHAPES = [
    ("own.W", EMBED, OWN_IN), ("own.b", EMBED, 1),
    ("intruder.W", EMBED, INTRUDER_IN), ("intruder.b", EMBED, 1),
    ("attention.W", EMBED, EMBED), ("context.W", EMBED, EMBED),
    ("trunk1.W", TRUNK, 2 * EMBED), ("trunk1.b", TRUNK, 1),
    ("trunk2.W", TRUNK, TRUNK), ("trunk2.b", TRUNK, 1),
    ("policy.W", ACTIONS, TRUNK), ("policy.b", ACTIONS, 1),
    ("value.W", 1, TRUNK), ("value.b", 1, 1),
]
PARAMETER_COUNT = sum(r * c for _, r, c in SHAPES)  # 167,172
DISTURBED_STATES, DROPOUT_PASSES, NOISE_AMPLITUDE = 5, 5, 0.1


def load_model(path):
    """Returns (header dict, {tensor name: float32 array rows x cols}); raises ValueError."""
    with open(path, "rb") as f:
        data = f.read()
    fail = lambda why: ValueError(f"model file {path}: {why}")
    fixed = len(MAGIC) + 8
    if len(data) < fixed or data[:8] != MAGIC:
        raise fail("not a D2MAV-A model file (bad magic or truncated)")
    version, header_len = struct.unpack_from("<II", data, 8)
    if version != FORMAT_VERSION:
        raise fail(f"format version {version}, this script reads version {FORMAT_VERSION}")
    pos = fixed + header_len
    if len(data) < pos + 8:
        raise fail(f"truncated ({len(data)} bytes; ends inside the header or parameter count)")
    (count,) = struct.unpack_from("<Q", data, pos)
    if count != PARAMETER_COUNT:
        raise fail(f"mismatched architecture: {count} parameters, expected {PARAMETER_COUNT}")
    end = pos + 8 + 4 * count
    if len(data) != end + 4:
        raise fail(f"{'truncated' if len(data) < end + 4 else 'corrupted'} ({len(data)} bytes, expected {end + 4})")
    (stored,) = struct.unpack_from("<I", data, end)
    if stored != zlib.crc32(data[:end]):
        raise fail("corrupted (CRC-32 mismatch)")
    try:
        header = json.loads(data[fixed:pos].decode("utf-8"))
    except ValueError as e:
        raise fail(f"corrupted header: {e}") from None
    if header.get("architecture") != ARCHITECTURE:
        raise fail(f"mismatched architecture '{header.get('architecture')}'")
    flat = np.frombuffer(data, dtype="<f4", count=count, offset=pos + 8)
    if not np.isfinite(flat).all():
        raise fail("corrupted (non-finite parameters)")
    tensors, off = {}, 0
    for name, rows, cols in SHAPES:
        # Eigen is column-major: element (i, j) at i + j*rows, i.e. Fortran order.
        tensors[name] = flat[off:off + rows * cols].reshape((rows, cols), order="F").astype(np.float32)
        off += rows * cols
    return header, tensors


class D2mavA(nn.Module):
    """Same math as network.cc; Eigen's (out x in) W is torch.nn.Linear's weight as is."""

    def __init__(self, tensors):
        super().__init__()
        self.own = nn.Linear(OWN_IN, EMBED)
        self.intruder = nn.Linear(INTRUDER_IN, EMBED)
        self.attention = nn.Linear(EMBED, EMBED, bias=False)  # only its weight is used
        self.context = nn.Linear(EMBED, EMBED, bias=False)
        self.trunk1 = nn.Linear(2 * EMBED, TRUNK)
        self.trunk2 = nn.Linear(TRUNK, TRUNK)
        self.policy = nn.Linear(TRUNK, ACTIONS)
        self.value = nn.Linear(TRUNK, 1)
        with torch.no_grad():
            for layer in ("own", "intruder", "attention", "context", "trunk1", "trunk2", "policy", "value"):
                mod = getattr(self, layer)
                mod.weight.copy_(torch.from_numpy(tensors[layer + ".W"]))
                if mod.bias is not None:
                    mod.bias.copy_(torch.from_numpy(tensors[layer + ".b"][:, 0]))
        self.eval()

    def encode(self, own, intruders):
        """own [B, 5], intruders [B, K, 7] (same K for every state) -> trunk input z0 [B, 256]."""
        s = F.leaky_relu(self.own(own), LEAK)
        if intruders.shape[1] == 0:  # nothing to attend to: zero context
            ctx = torch.zeros_like(s)
        else:
            h = F.leaky_relu(self.intruder(intruders), LEAK)              # [B, K, 128]
            # score_i = (W_a h_i) . s = h_i . (W_a^T s): one query per state, not per intruder.
            query = s @ self.attention.weight                             # rows of (W_a^T s)
            alpha = torch.softmax(torch.bmm(h, query.unsqueeze(2)).squeeze(2), dim=1)
            ctx = torch.bmm(alpha.unsqueeze(1), h).squeeze(1)             # sum alpha_i h_i
        return torch.cat((s, torch.tanh(self.context(ctx))), dim=1)

    def trunk(self, z0, masks=None):
        """Trunk output [R, 256]; masks = (mask1, mask2), entries 0 or 1/(1-p), or None."""
        d = F.leaky_relu(self.trunk1(z0), LEAK)
        if masks is not None:
            d = d * masks[0]
        d = F.leaky_relu(self.trunk2(d), LEAK)
        if masks is not None:
            d = d * masks[1]
        return d

    def forward(self, own, intruders, masks=None):
        """Policy probabilities [B, 3] and value [B, 1]."""
        d = self.trunk(self.encode(own, intruders), masks)
        return torch.softmax(self.policy(d), dim=1), self.value(d)

    def policy_probs(self, z0, masks):
        return torch.softmax(self.policy(self.trunk(z0, masks)), dim=1)


def dropout_masks(rows, p, gen):
    """Inverted-dropout masks for both trunk layers."""
    keep = 1.0 - p
    return tuple(torch.empty(rows, TRUNK).bernoulli_(keep, generator=gen).mul_(1.0 / keep) for _ in range(2))


def disturbed_states(own, intruders, gen):
    """DA: 5 copies of the state with U(-a, a) noise on every feature, clipped to [0, 1]."""
    m, a = DISTURBED_STATES, NOISE_AMPLITUDE
    o = own.expand(m, -1)
    i = intruders.expand(m, -1, -1)
    noise = lambda t: (torch.rand(t.shape, generator=gen) * (2 * a) - a)
    return (o + noise(o)).clamp_(0.0, 1.0), (i + noise(i)).clamp_(0.0, 1.0)


def median_us(fn, reps):
    for _ in range(max(50, reps // 10)):  # warm-up: allocator, kernels, caches
        fn()
    times = []
    for _ in range(reps):
        t0 = time.perf_counter_ns()
        fn()
        times.append(time.perf_counter_ns() - t0)
    times.sort()
    return round(times[len(times) // 2] / 1000.0, 2)


def blas_summary():
    """What BLAS torch uses: the build's BLAS_INFO plus the library actually mapped."""
    info = re.findall(r"\bBLAS_INFO=[^,\s]+", torch.__config__.show())
    torch.ones(64, 64) @ torch.ones(64, 64)  # make sure the BLAS library is loaded
    try:
        with open("/proc/self/maps") as f:
            libs = sorted({os.path.basename(l.split()[-1]) for l in f if "blas" in l.lower() and "/" in l})
    except OSError:
        libs = []
    if libs:
        info.append("loaded " + ",".join(libs))
    return "; ".join(info)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", required=True)
    ap.add_argument("--intruders", type=int, required=True)
    ap.add_argument("--reps", type=int, default=2000)
    ap.add_argument("--check-input")
    args = ap.parse_args()
    if args.intruders < 0 or args.reps < 1:
        ap.error("--intruders must be >= 0 and --reps >= 1")

    torch.set_num_threads(1)
    try:
        header, tensors = load_model(args.model)
    except (OSError, ValueError) as e:
        sys.exit(f"torch_reference.py: {e}")
    net = D2mavA(tensors)
    p = float(header.get("dropout_p", 0.2))
    gen = torch.Generator().manual_seed(1)
    k, m, n = args.intruders, DISTURBED_STATES, DROPOUT_PASSES

    with torch.inference_mode():
        if args.check_input:
            with open(args.check_input) as f:
                chk = json.load(f)
            own = torch.tensor([chk["own"]], dtype=torch.float32)
            ints = torch.tensor(chk["intruders"], dtype=torch.float32).reshape(1, -1, INTRUDER_IN)
            probs, _ = net(own, ints)
            diff = (probs[0].double() - torch.tensor(chk["probs"], dtype=torch.float64)).abs().max().item()
            print(json.dumps({"check": {"max_abs_diff": diff}}), flush=True)

        own = torch.rand(1, OWN_IN, generator=gen)
        ints = torch.rand(1, k, INTRUDER_IN, generator=gen)

        def batched():  # the whole network on 25 rows, each disturbed state repeated n times
            o, i = disturbed_states(own, ints, gen)
            return net.policy_probs(net.encode(o.repeat_interleave(n, 0), i.repeat_interleave(n, 0)),
                                    dropout_masks(m * n, p, gen))

        def shared():  # encoders + attention once per disturbed state, trunk on 25 rows
            o, i = disturbed_states(own, ints, gen)
            return net.policy_probs(net.encode(o, i).repeat_interleave(n, 0), dropout_masks(m * n, p, gen))

        def sequential():  # 25 separate single-state passes
            o, i = disturbed_states(own, ints, gen)
            return [net.policy_probs(net.encode(o[j:j + 1], i[j:j + 1]), dropout_masks(1, p, gen))
                    for j in range(m) for _ in range(n)]

        result = {
            "torch_version": torch.__version__,
            "threads": torch.get_num_threads(),
            "blas": blas_summary(),
            "intruders": k,
            "forward_1_us": median_us(lambda: net(own, ints), args.reps),
            "dada_batched_25_us": median_us(batched, args.reps),
            "dada_shared_encoders_us": median_us(shared, args.reps),
            "dada_sequential_25_us": median_us(sequential, args.reps),
        }
    print(json.dumps(result), flush=True)


if __name__ == "__main__":
    main()
