"""Several critics' MLPs as one module: stacked weights, one batched matrix product per layer for all critics.

Each hidden layer of each critic is Linear → Dropout → LayerNorm → activation, as DroQ puts them. Every layer,
the first and the one-unit output too, is one batched product over the critics, and the activations stay laid
out critic by critic, so no layer copies a transposed tensor. Dropout masks come from 16 random bits per unit (a
fifth of the time of torch's Bernoulli draw on the CPU), so the rate is kept to the nearest multiple of 2⁻¹⁶.
Before a layer norm, inverted dropout's 1 / (1 - rate) is not a multiplication: LayerNorm(c·h, ε) is
LayerNorm(h, ε / c²), so the scale goes into ε.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping, Sequence

import torch
from torch import nn
from torch.nn import functional

BITS = 16  # random bits per dropout decision
LAYER_NORM_EPS = 1e-5  # added to the variance in layer norm, as nn.LayerNorm's default


def uniform_parameter(shape: Sequence[int], fan_in: int) -> nn.Parameter:
    """A parameter drawn as nn.Linear draws its weights and biases: uniform in ±1/√fan_in."""
    bound = 1.0 / math.sqrt(fan_in)
    return nn.Parameter(torch.empty(shape).uniform_(-bound, bound))


def keep_mask(shape: torch.Size, drop_levels: int, like: torch.Tensor | None = None) -> torch.Tensor:
    """A mask, 0 where an element is dropped (probability drop_levels / 2¹⁶, from 16 random bits), else 1.

    Of `like`'s dtype and device (float32 on the CPU without it).
    """
    dtype, device = (torch.float32, None) if like is None else (like.dtype, like.device)
    count = math.prod(shape)
    words = torch.empty((count + 3) // 4, dtype=torch.int64, device=device).random_(-(2**63), None)  # 64 bits
    bits = words.view(torch.int16)[:count].view(shape).to(dtype)  # uniform on the integers -2¹⁵ … 2¹⁵ - 1
    mask = torch.empty(shape, dtype=dtype, device=device)
    return torch.ge(bits, drop_levels - 2 ** (BITS - 1), out=mask)  # into a float out: 5× a bool's speed


class CriticEnsemble(nn.Module):
    """`n_critics` MLPs from `sizes[0]` inputs to one output each, through the hidden `sizes[1:]`."""

    def __init__(
        self,
        n_critics: int,
        sizes: Sequence[int],
        dropout_rate: float,
        layer_norm: bool,
        activation_fn: type[nn.Module] = nn.ReLU,
    ) -> None:
        super().__init__()
        if len(sizes) < 2:
            raise ValueError(f"sizes={list(sizes)}: an input size and at least one hidden layer")
        self.n_critics = n_critics
        self.sizes = list(sizes)
        self.drop_levels = round(dropout_rate * 2**BITS)
        self.dropout_rate = self.drop_levels / 2**BITS  # the rate kept, to 2⁻¹⁶
        self.layer_norm = layer_norm
        self.activation = activation_fn()
        inputs, first, hidden = sizes[0], sizes[1], list(itertools.pairwise(sizes[1:]))
        self.input_weight = uniform_parameter((inputs, n_critics * first), inputs)
        self.input_bias = uniform_parameter((n_critics * first,), inputs)
        self.hidden_weights = nn.ParameterList(uniform_parameter((n_critics, a, b), a) for a, b in hidden)
        self.hidden_biases = nn.ParameterList(uniform_parameter((n_critics, 1, b), a) for a, b in hidden)
        widths = sizes[1:] if layer_norm else []
        self.norm_scales = nn.ParameterList(nn.Parameter(torch.ones(n_critics, 1, w)) for w in widths)
        self.norm_shifts = nn.ParameterList(nn.Parameter(torch.zeros(n_critics, 1, w)) for w in widths)
        self.output_weight = uniform_parameter((n_critics, 1, sizes[-1]), sizes[-1])
        self.output_bias = uniform_parameter((n_critics, 1, 1), sizes[-1])

    def forward(self, inputs: torch.Tensor) -> torch.Tensor:
        """The critics' values of a batch of inputs: shape (n_critics, batch, 1)."""
        first = self.input_weight.view(self.sizes[0], self.n_critics, -1).transpose(0, 1)
        shared = inputs.expand(self.n_critics, *inputs.shape)
        hidden = self._after_linear(torch.baddbmm(self.input_bias.view(self.n_critics, 1, -1), shared, first), 0)
        for layer, (weight, bias) in enumerate(zip(self.hidden_weights, self.hidden_biases, strict=True), 1):
            hidden = self._after_linear(torch.baddbmm(bias, hidden, weight), layer)
        return torch.baddbmm(self.output_bias, hidden, self.output_weight.transpose(1, 2))

    def _after_linear(self, hidden: torch.Tensor, layer: int) -> torch.Tensor:
        scale = 1.0  # inverted dropout's 1 / (1 - rate) on the kept elements
        if self.training and self.drop_levels > 0:
            hidden = hidden * keep_mask(hidden.shape, self.drop_levels, hidden)
            scale = 1.0 / (1.0 - self.dropout_rate)
        if self.layer_norm:  # LayerNorm(scale·h, ε) = LayerNorm(h, ε / scale²): the scale lands in ε
            normalized = functional.layer_norm(hidden, hidden.shape[-1:], eps=LAYER_NORM_EPS / scale**2)
            hidden = torch.addcmul(self.norm_shifts[layer], normalized, self.norm_scales[layer])
        elif scale != 1.0:
            hidden = hidden * scale
        return self.activation(hidden)

    def stacked_state(self, sequential: Mapping[str, torch.Tensor], prefix: str = "") -> dict[str, torch.Tensor]:
        """This module's state from the state of separate MLPs `{prefix}qf0`, `qf1`, … (SB3's `create_mlp` layout)."""
        state = {name: value.detach().clone() for name, value in self.state_dict().items()}
        for index in range(self.n_critics):
            own = f"{prefix}qf{index}."
            layers = [
                key[len(own) : -len(".weight")] for key in sequential if key.startswith(own) and key.endswith(".weight")
            ]
            names = [f"{own}{layer}" for layer in sorted(layers, key=int)]
            linears = [name for name in names if sequential[f"{name}.weight"].dim() == 2]
            norms = [name for name in names if sequential[f"{name}.weight"].dim() == 1]
            columns = slice(index * self.sizes[1], (index + 1) * self.sizes[1])
            state["input_weight"][:, columns] = sequential[f"{linears[0]}.weight"].T
            state["input_bias"][columns] = sequential[f"{linears[0]}.bias"]
            for layer, name in enumerate(linears[1:-1]):
                state[f"hidden_weights.{layer}"][index] = sequential[f"{name}.weight"].T
                state[f"hidden_biases.{layer}"][index, 0] = sequential[f"{name}.bias"]
            for layer, name in enumerate(norms):
                state[f"norm_scales.{layer}"][index, 0] = sequential[f"{name}.weight"]
                state[f"norm_shifts.{layer}"][index, 0] = sequential[f"{name}.bias"]
            state["output_weight"][index, 0] = sequential[f"{linears[-1]}.weight"][0]
            state["output_bias"][index, 0] = sequential[f"{linears[-1]}.bias"]
        return state
