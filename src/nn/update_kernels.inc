// The element-wise parameter updates (Adam with the fused soft update, and
// the soft update alone) on one target's vectors: included by each kernel
// TU (gemm_avx512.cpp, gemm_avx2.cpp) inside its own namespace, after it
// has defined, in an anonymous namespace:
//   kLanes, Vec, Mask; tail_mask(rows); and always-inline vset1, vload,
//   vstore, vload_tail (zero in masked lanes), vstore_tail, vfmadd, vmul,
//   vadd, vsub, vdiv, vsqrt.
// One source, so the targets cannot drift apart. Every lane computes
// update_kernels.hpp's scalar formula with the same IEEE operations (fused
// where it fuses), so every target and the generic path give the same bits;
// the last partial vector is masked, not a scalar loop. No #include here:
// the file is text inside a namespace.

void adam_step(float* theta, const float* g, float* m, float* v, KIndex n, const AdamScalars& c,
               float* target, float blend_a, float blend_b) {
  const Vec b1 = vset1(c.beta1), g1 = vset1(c.g1);
  const Vec b2 = vset1(c.beta2), g2 = vset1(c.g2);
  const Vec step = vset1(c.step_size), isb = vset1(c.inv_sqrt_bc2), eps = vset1(c.epsilon);
  const Vec pa = vset1(blend_a), pb = vset1(blend_b);
  // m ← β₁m + (1−β₁)g, v ← β₂v + (1−β₂)g², θ ← θ − α̂·m / (√v·c₂ + ε),
  // θ' ← aθ + bθ'.
  const auto lanes = [&](auto load, auto store, KIndex i) {
    const Vec gr = load(g + i);
    const Vec mm = vfmadd(b1, load(m + i), vmul(g1, gr));
    const Vec vv = vfmadd(b2, load(v + i), vmul(g2, vmul(gr, gr)));
    store(m + i, mm);
    store(v + i, vv);
    // + (v − v): 0 for a finite v, NaN where v overflowed. The IEEE step at
    // v = ∞ is 0, which would freeze the parameter silently; the NaN shows
    // in the next loss instead, the only per-update check (DdpgAgent).
    const Vec th = vadd(vsub(load(theta + i), vdiv(vmul(step, mm), vfmadd(vsqrt(vv), isb, eps))),
                        vsub(vv, vv));
    store(theta + i, th);
    if (target != nullptr) store(target + i, vfmadd(pa, th, vmul(pb, load(target + i))));
  };
  const KIndex packed = n / kLanes * kLanes;
  for (KIndex i = 0; i < packed; i += kLanes) {
    lanes([](const float* p) { return vload(p); }, [](float* p, Vec x) { vstore(p, x); }, i);
  }
  if (packed < n) {
    const Mask mask = tail_mask(n - packed);
    lanes([mask](const float* p) { return vload_tail(p, mask); },
          [mask](float* p, Vec x) { vstore_tail(p, x, mask); }, packed);
  }
}

void polyak(float* target, const float* source, KIndex n, float blend_a, float blend_b) {
  const Vec pa = vset1(blend_a), pb = vset1(blend_b);
  const KIndex packed = n / kLanes * kLanes;
  for (KIndex i = 0; i < packed; i += kLanes) {
    vstore(target + i, vfmadd(pa, vload(source + i), vmul(pb, vload(target + i))));
  }
  if (packed < n) {
    const Mask mask = tail_mask(n - packed);
    vstore_tail(target + packed,
                vfmadd(pa, vload_tail(source + packed, mask), vmul(pb, vload_tail(target + packed, mask))),
                mask);
  }
}
