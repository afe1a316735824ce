#!/usr/bin/env python3
"""The official C2G2 latent sampler's computation in PyTorch, timed.

The baseline the SDK's sampler is measured against: the noise predictor at
TED Expressive widths (spec/c2g2_reference.md §6.2: Linear(291, 256), a
positional table, 4 + 4 pre-norm ViT blocks of 256 with 8 heads, an MLP of
1024 with exact GELU, LayerNorms, a 256 → 128 → 128 head) under
classifier-free guidance (one network call on a doubled batch), inside the
DDPM loop of §6.5 (posterior variance, the temporally correlated noise for
1 < t < 25). Written from the specification; the weights are random, which
does not change the cost. Runs under the python3 that has PyTorch (Debian:
python3-torch).

usage: bench/python_reference.py [--threads N] [--steps-timed N] [--windows N] [--json FILE]
"""
import argparse
import json
import math
import time

import torch
from torch import nn

FRAMES, LATENT, CONTEXT, WIDTH, HEADS, DEPTH, MLP = 34, 128, 160, 256, 8, 4, 1024
GUIDANCE, T0, STEPS = 1.15, 25, 500


class Block(nn.Module):
    """x += MHSA(LN(x)); x += MLP(LN(x)), fused qkv with bias."""

    def __init__(self):
        super().__init__()
        self.norm1, self.norm2 = nn.LayerNorm(WIDTH), nn.LayerNorm(WIDTH)
        self.qkv, self.proj = nn.Linear(WIDTH, 3 * WIDTH), nn.Linear(WIDTH, WIDTH)
        self.fc1, self.fc2 = nn.Linear(WIDTH, MLP), nn.Linear(MLP, WIDTH)
        self.scale = (WIDTH // HEADS) ** -0.5

    def forward(self, x):
        b, n, c = x.shape
        qkv = self.qkv(self.norm1(x)).reshape(b, n, 3, HEADS, c // HEADS).permute(2, 0, 3, 1, 4)
        q, k, v = qkv[0], qkv[1], qkv[2]
        attn = ((q @ k.transpose(-2, -1)) * self.scale).softmax(dim=-1)
        x = x + self.proj((attn @ v).transpose(1, 2).reshape(b, n, c))
        return x + self.fc2(nn.functional.gelu(self.fc1(self.norm2(x))))


class NoisePredictor(nn.Module):
    def __init__(self):
        super().__init__()
        self.linear = nn.Linear(LATENT + 3 + CONTEXT, WIDTH)
        self.pos = nn.Parameter(torch.randn(1, FRAMES, WIDTH))
        self.blocks = nn.ModuleList(Block() for _ in range(DEPTH))
        self.norm = nn.LayerNorm(WIDTH)
        self.decoder_blocks = nn.ModuleList(Block() for _ in range(DEPTH))
        self.decoder_norm = nn.LayerNorm(WIDTH)
        self.out = nn.Sequential(nn.Linear(WIDTH, 128), nn.LeakyReLU(True), nn.Linear(128, LATENT))

    def forward(self, x, beta, context):
        b = x.size(0)
        time = torch.stack([beta, torch.sin(beta), torch.cos(beta)], dim=-1).view(b, 1, 3).expand(b, FRAMES, 3)
        h = self.linear(torch.cat([x, time, context], dim=-1)) + self.pos
        for block in self.blocks:
            h = block(h)
        h = self.norm(h)
        for block in self.decoder_blocks:
            h = block(h)
        return self.out(self.decoder_norm(h))


def schedule():
    betas = torch.cat([torch.zeros(1), torch.linspace(1e-4, 0.02, STEPS)])
    alphas = 1 - betas
    alpha_bars = torch.exp(torch.cumsum(torch.log(alphas), 0))
    sigmas = torch.zeros_like(betas)
    sigmas[2:] = torch.sqrt(betas[2:] * (1 - alpha_bars[1:-1]) / (1 - alpha_bars[2:]))
    return betas, alphas, alpha_bars, sigmas


def guided_eps(net, x, beta, doubled_context):
    out = net(torch.cat([x, x]), torch.full((2 * x.size(0),), float(beta)), doubled_context)
    e_u, e_c = out.chunk(2)
    return e_u + GUIDANCE * (e_c - e_u)


def ddpm_window(net, doubled_context, sched):
    betas, alphas, alpha_bars, sigmas = sched
    x = torch.randn(1, FRAMES, LATENT)
    for t in range(STEPS, 0, -1):
        z = torch.randn_like(x) if t > 1 else torch.zeros_like(x)
        if 1 < t < T0:  # the temporally correlated noise
            a = (t - T0) ** 2 / T0 ** 2
            z = math.sqrt(1 - a * a) * torch.randn_like(x) + a * torch.randn(1, 1, LATENT)
        eps = guided_eps(net, x, betas[t], doubled_context)
        x = (x - betas[t] / torch.sqrt(1 - alpha_bars[t]) * eps) / torch.sqrt(alphas[t]) + sigmas[t] * z
    return x


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--steps-timed", type=int, default=200, help="guided steps timed on their own")
    p.add_argument("--windows", type=int, default=2, help="DDPM-500 windows timed (the best is kept)")
    p.add_argument("--json", help="also write the figures as JSON")
    a = p.parse_args()
    torch.set_num_threads(a.threads)
    torch.manual_seed(0)
    net = NoisePredictor().eval()
    context = torch.randn(1, FRAMES, CONTEXT)
    doubled_context = torch.cat([torch.randn(1, 1, CONTEXT).expand(1, FRAMES, CONTEXT), context])
    sched = schedule()
    with torch.no_grad():
        x = torch.randn(1, FRAMES, LATENT)
        for _ in range(20):  # warm-up
            guided_eps(net, x, sched[0][250], doubled_context)
        best_step = math.inf
        for _ in range(5):
            start = time.perf_counter()
            for _ in range(a.steps_timed // 5):
                guided_eps(net, x, sched[0][250], doubled_context)
            best_step = min(best_step, (time.perf_counter() - start) / (a.steps_timed // 5))
        best_window = math.inf
        for _ in range(a.windows):
            start = time.perf_counter()
            ddpm_window(net, doubled_context, sched)
            best_window = min(best_window, time.perf_counter() - start)
    result = {"torch": torch.__version__, "threads": a.threads, "guided_step_ms": best_step * 1000,
              "ddpm500_window_s": best_window}
    print(f"python reference (torch {torch.__version__}, {a.threads} threads): guided step {best_step * 1000:.2f} ms, "
          f"DDPM-500 window {best_window:.2f} s")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(result, f, indent=2)


if __name__ == "__main__":
    main()
