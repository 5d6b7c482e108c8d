"""A stacked network's parameters, gradients and Adam moments as column blocks of one
(G, P) buffer each, so that the clip, the Adam step and the soft update are one kernel per
network instead of one per parameter.

Every parameter of a stacked network has the G networks on dim 0; here parameter i is
columns ``off_i .. off_i + n_i`` of each buffer, in each row laid out as its own shape. The
per-network gradient norm is then one ``vector_norm`` over dim 1, Adam one fused kernel on one
tensor, and eq. (15) one ``lerp_``. The parameters are views of ``data`` (not contiguous: row
stride P), which ``torch.bmm`` and the elementwise kernels read as they are.

PyTorch's fused Adam reads each parameter's memory as if contiguous, so it must never see
these views: :func:`adam_step` runs the kernel on the whole buffers, and
:meth:`FlatNet.release` makes the parameters ordinary contiguous tensors again before any other
optimizer step (:class:`mcec.algos.learner.Learner` does so whenever it leaves the
hand-written update, through :func:`refresh` and :func:`release_all`). State dicts of views
are made contiguous before they are saved (:func:`contiguous`): ``torch.save`` of a view writes
its whole buffer, and a loaded view would reach the fused kernel.
"""

from __future__ import annotations

import torch
from torch import Tensor, nn
from torch.optim import optimizer as _optim

Optimizers = dict[str, torch.optim.Optimizer]


class FlatNet:
    """``params`` (each (G, ...)) moved into the columns of ``data`` (G, P) and, with
    ``grads``, their ``.grad`` set to views of ``grad`` (G, P), with the values they held
    (a target network has none).
    Adam's moments are added by :func:`adam_step`."""

    def __init__(self, params: list[nn.Parameter], grads: bool = True) -> None:
        g = params[0].shape[0]
        if any(p.shape[0] != g for p in params):
            raise ValueError("a flat network needs every parameter with the same leading dim")
        self.params = params
        sizes = [p[0].numel() for p in params]
        self.blocks = [(sum(sizes[:i]), sum(sizes[:i + 1])) for i in range(len(sizes))]
        p0 = params[0]
        self.data = torch.empty(g, sum(sizes), dtype=p0.dtype, device=p0.device)
        self.grad = torch.zeros_like(self.data) if grads else None
        self.moments: tuple[Tensor, Tensor, Tensor] | None = None  # exp_avg, exp_avg_sq, step
        with torch.no_grad():
            for i, p in enumerate(params):
                self.data[:, slice(*self.blocks[i])].copy_(p.reshape(g, -1))
                p.data = self.view(self.data, i)
                if self.grad is not None:
                    grad = self.view(self.grad, i)
                    if p.grad is not None:  # kept: a step may follow
                        grad.copy_(p.grad)
                    p.grad = grad
        self._ptrs = [p.data_ptr() for p in params]
        self._grad_ptrs = ([p.grad.data_ptr() for p in params if p.grad is not None]
                           if grads else [])
        self._moment_ptrs: list[tuple[int, int]] = []

    def view(self, buf: Tensor, i: int) -> Tensor:
        """Parameter i's block of a (G, P) buffer, shaped as the parameter."""
        return buf[:, slice(*self.blocks[i])].view(self.params[i].shape)

    def intact(self) -> bool:
        """Whether every parameter (and its gradient) is still a view of the buffers: a
        ``module.to(...)`` or an assignment to ``.data`` or ``.grad`` undoes that."""
        if [p.data_ptr() for p in self.params] != self._ptrs:
            return False
        return self.grad is None or [
            -1 if p.grad is None else p.grad.data_ptr() for p in self.params] == self._grad_ptrs

    def release(self, opt: torch.optim.Optimizer | None = None) -> None:
        """Make the parameters, their gradients and ``opt``'s moments of them contiguous
        tensors of their own again, with the same values."""
        with torch.no_grad():
            for p in self.params:
                if p.data_ptr() in self._ptrs:
                    p.data = p.data.clone(memory_format=torch.contiguous_format)
                if p.grad is not None and p.grad.data_ptr() in self._grad_ptrs:
                    p.grad = p.grad.clone(memory_format=torch.contiguous_format)
            if opt is not None:
                for p in self.params:
                    for k, v in opt.state.get(p, {}).items():
                        if isinstance(v, Tensor) and v.dim() > 0:
                            opt.state[p][k] = v.clone(memory_format=torch.contiguous_format)
        self._ptrs, self._grad_ptrs, self._moment_ptrs = [], [], []
        self.moments = None


def clip_(flat: FlatNet, max_norm: float) -> Tensor:
    """:func:`mcec.algos.learner.clip_grad_per_network` on the flat gradient: scale each of
    the G networks' gradients by min(1, max_norm / (norm + 1e-6)); returns the (G,) norms."""
    assert flat.grad is not None
    norm = torch.linalg.vector_norm(flat.grad, dim=1)
    scale = norm.add(1e-6).reciprocal_().mul_(max_norm).clamp_(max=1.0)
    flat.grad.mul_(scale.unsqueeze(1))
    return norm


def adam_step(opt: torch.optim.Optimizer, flat: FlatNet) -> bool:
    """``opt.step()`` for a fused single-group Adam over ``flat.params`` without hooks, as
    one fused kernel on the (G, P) buffers; False (nothing done) where that does not apply.

    The moments live in two more (G, P) buffers, and ``opt.state`` holds views of them and
    one shared step count, so ``opt.state_dict()`` saves (and a checkpoint restores) what
    ``opt.step()`` would. Moments that are not those views (the first step, or a
    ``load_state_dict``) are copied in first.
    """
    params = opt.param_groups[0]["params"]
    if (flat.grad is None or not fused_adam_applies(opt) or len(params) != len(flat.params)
            or any(p is not q for p, q in zip(params, flat.params, strict=True))):
        return False
    states = [opt.state.get(p) for p in flat.params]
    m = flat.moments
    if m is None or any(not st or st["step"] is not m[2] for st in states) or [
            (st["exp_avg"].data_ptr(), st["exp_avg_sq"].data_ptr())  # type: ignore[index]
            for st in states] != flat._moment_ptrs:
        m = _adopt(opt, flat, states)
        if m is None:
            return False
    group = opt.param_groups[0]
    beta1, beta2 = group["betas"]
    m[2].add_(1)
    torch._fused_adam_(
        [flat.data], [flat.grad], [m[0]], [m[1]], [], [m[2]], amsgrad=False, lr=group["lr"],
        beta1=beta1, beta2=beta2, weight_decay=group["weight_decay"], eps=group["eps"],
        maximize=False, grad_scale=None, found_inf=None)
    return True


def _adopt(opt: torch.optim.Optimizer, flat: FlatNet,
           states: list[dict | None]) -> tuple[Tensor, Tensor, Tensor] | None:
    """Moments in flat buffers, with the values ``opt.state`` holds (zeros and step 0 where
    it holds none), and ``opt.state`` pointed at them; None where the parameters' step counts
    differ (a step that skipped one), which one count cannot represent."""
    have = [st for st in states if st]
    if have and (len(have) < len(states) or len({float(st["step"]) for st in have}) > 1):
        return None
    exp_avg, exp_avg_sq = torch.zeros_like(flat.data), torch.zeros_like(flat.data)
    step = (have[0]["step"].detach().clone() if have else
            torch.zeros((), dtype=torch.float32, device=flat.data.device))
    with torch.no_grad():
        for i, (p, st) in enumerate(zip(flat.params, states, strict=True)):
            if st:
                flat.view(exp_avg, i).copy_(st["exp_avg"])
                flat.view(exp_avg_sq, i).copy_(st["exp_avg_sq"])
            opt.state[p] = {"step": step, "exp_avg": flat.view(exp_avg, i),
                            "exp_avg_sq": flat.view(exp_avg_sq, i)}
    flat.moments = (exp_avg, exp_avg_sq, step)
    flat._moment_ptrs = [(opt.state[p]["exp_avg"].data_ptr(), opt.state[p]["exp_avg_sq"].data_ptr())
                         for p in flat.params]
    return flat.moments


def fused_adam_applies(opt: torch.optim.Optimizer) -> bool:
    """Whether ``opt.step()`` is exactly the fused Adam kernel on its one parameter group: a
    fused, single-group Adam with float hyperparameters, no amsgrad, maximize, capturable,
    differentiable or decoupled weight decay, no gradient scaling and no step hooks."""
    group = opt.param_groups[0]
    return not (
        len(opt.param_groups) != 1 or not isinstance(opt, torch.optim.Adam)
        or not group.get("fused") or group.get("amsgrad") or group.get("maximize")
        or group.get("differentiable") or group.get("capturable")
        or group.get("decoupled_weight_decay")
        or not all(isinstance(v, float) for v in (group["lr"], *group["betas"]))
        or opt._optimizer_step_pre_hooks or opt._optimizer_step_post_hooks
        or _optim._global_optimizer_pre_hooks or _optim._global_optimizer_post_hooks
        or getattr(opt, "grad_scale", None) is not None
        or getattr(opt, "found_inf", None) is not None)


def refresh(flats: dict[str, FlatNet], nets: dict[str, list[nn.Parameter]],
            opts: Optimizers) -> dict[str, FlatNet]:
    """``flats`` with a :class:`FlatNet` for each of ``nets`` (name -> parameters), made anew
    for any whose parameters have left theirs (a ``.to()``, ``.data`` assigned). Networks with
    an optimizer in ``opts`` get gradient buffers; the others (targets) none."""
    for name, params in nets.items():
        f = flats.get(name)
        if f is None or not f.intact():
            if f is not None:
                f.release(opts.get(name))
            flats[name] = FlatNet(params, grads=name in opts)
    return flats


def release_all(flats: dict[str, FlatNet], opts: Optimizers) -> None:
    """:meth:`FlatNet.release` of every network in ``flats``, which is emptied."""
    for name, f in flats.items():
        f.release(opts.get(name))
    flats.clear()


def contiguous(state: object) -> object:
    """A (nested) state dict with every tensor contiguous (a copy where it was a view)."""
    if isinstance(state, Tensor):
        return state.contiguous()
    if isinstance(state, dict):
        out = type(state)((k, contiguous(v)) for k, v in state.items())
        if hasattr(state, "_metadata"):  # a module state dict's versions, for load_state_dict
            out._metadata = state._metadata  # type: ignore[attr-defined]
        return out
    if isinstance(state, list):
        return [contiguous(v) for v in state]
    return state


def fused_adam_step(opt: torch.optim.Optimizer) -> None:
    """``opt.step()``. For a fused single-group Adam whose state exists and which has no hooks,
    the two kernels ``step`` itself ends in (``_foreach_add_`` on the step counts, then
    ``_fused_adam_``), called directly: ``Optimizer.step``'s Python bookkeeping is ~0.15 ms, as
    long as the kernel for these small networks."""
    group = opt.param_groups[0]
    params: list[Tensor] = group["params"]
    if not all(p.is_contiguous() for p in params):
        # mcec.algos.flat's views: PyTorch's fused Adam would read them as contiguous
        raise RuntimeError("Adam step on non-contiguous parameters (flat buffers not released)")
    if not fused_adam_applies(opt):
        own_steps(opt)
        opt.step()
        return
    grads = [p.grad for p in params if p.grad is not None]
    states = [opt.state.get(p) for p in params]
    if len(grads) < len(params) or any(not st for st in states):
        own_steps(opt)
        opt.step()  # skipped parameters, or the first step (it creates the state)
        return
    beta1, beta2 = group["betas"]
    steps = [st["step"] for st in states]  # type: ignore[index]
    _count_step(states, steps)  # type: ignore[arg-type]
    torch._fused_adam_(
        params, grads, [st["exp_avg"] for st in states],  # type: ignore[index]
        [st["exp_avg_sq"] for st in states], [], steps,  # type: ignore[index]
        amsgrad=False, lr=group["lr"], beta1=beta1, beta2=beta2,
        weight_decay=group["weight_decay"], eps=group["eps"], maximize=False,
        grad_scale=None, found_inf=None)


def _count_step(states: list[dict[str, Tensor]], steps: list[Tensor]) -> None:
    """Add 1 to every parameter's Adam step count. The parameters of one optimizer step
    together, so on CPU, where their counts agree, they share one tensor (``steps`` is updated
    to it) and one ``add_`` moves all of them: ``_foreach_add_`` on CPU scalars falls back to
    one ``add_`` per parameter. Counts that differ (a step that skipped a parameter without a
    gradient) and counts on a GPU (a real foreach kernel, and comparing them would sync) are
    added by ``_foreach_add_``."""
    first = steps[0]
    if any(s is not first for s in steps):
        if first.device.type != "cpu" or len({float(s) for s in steps}) > 1:
            # once per tensor: counts this function made one tensor must not move twice
            torch._foreach_add_(list({id(s): s for s in steps}.values()), 1)
            return
        for i, st in enumerate(states):
            st["step"] = steps[i] = first
    first.add_(1)


def own_steps(opt: torch.optim.Optimizer) -> None:
    """Give every parameter its own step count again before ``opt.step()``, which adds 1 to
    each parameter's count: on counts that :func:`_count_step` made one tensor it would add
    once per parameter."""
    seen: set[int] = set()
    for st in opt.state.values():
        step = st.get("step")
        if isinstance(step, Tensor):
            if id(step) in seen:
                st["step"] = step.clone()
            seen.add(id(step))
