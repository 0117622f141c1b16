// The products' entry points (gemm_kernels.hpp) on one target's tiles:
// included by each kernel TU (gemm_avx512.cpp, gemm_avx2.cpp) inside its own
// namespace, after it has defined, in an anonymous namespace: Start, Out,
// drive_rows<S, kRelu> (the panels of a row-major walk, the target's shape),
// drive_transposed<S> (the panels of a transposed product, whose rows are
// a batch), transpose<Out>, and round_to_lanes. One source, so that the two
// targets take the same transposed forms for the same shapes, which is half
// of why they give the same bits. No #include here: the file is text inside
// a namespace.

void gemm_nn(const KernelScratch& ws, Index m, Index n, Index k, const float* a, Index lda,
             const float* b, Index ldb, float* c, Index ldc) {
  if (few_rows(m, n)) {
    // cᵀ(n×m) = bᵀ · aᵀ: b transposed (small), a(j, p) broadcast in place.
    const Index ldt = round_to_lanes(n);
    float* bt = ws.operand;
    float* ct = ws.result;
    transpose<Out::kStore>(k, n, b, ldb, bt, ldt);
    drive_transposed<Start::kZero>(*ws.queue, n, m, k, bt, ldt, a, /*sp=*/lda, /*sj=*/1, ct, ldt);
    transpose<Out::kAdd>(n, m, ct, ldt, c, ldc);
    return;
  }
  drive_rows<Start::kC>(*ws.queue, m, n, k, a, lda, b, /*sp=*/1, /*sj=*/ldb, c, ldc);
}

void dense_forward(const KernelScratch& ws, Index m, Index n, Index k, const float* w, Index ldw,
                   const float* x, Index ldx, const float* bias, bool relu, float* z, Index ldz) {
  PrefetchQueue& queue = *ws.queue;
  if (relu) drive_rows<Start::kBias, true>(queue, m, n, k, w, ldw, x, 1, ldx, z, ldz, bias);
  else drive_rows<Start::kBias, false>(queue, m, n, k, w, ldw, x, 1, ldx, z, ldz, bias);
}

void gemm_nt(const KernelScratch& ws, Index m, Index n, Index k, const float* a, Index lda,
             const float* b, Index ldb, float* c, Index ldc, bool accumulate) {
  if (few_rows(m, n)) {
    // cᵀ(n×m) = b · aᵀ: the same kernel with the operands swapped.
    const Index ldt = round_to_lanes(n);
    float* ct = ws.result;
    drive_rows<Start::kZero>(*ws.queue, n, m, k, b, ldb, a, /*sp=*/lda, /*sj=*/1, ct, ldt);
    if (accumulate) transpose<Out::kAdd>(n, m, ct, ldt, c, ldc);
    else transpose<Out::kStore>(n, m, ct, ldt, c, ldc);
    return;
  }
  PrefetchQueue& queue = *ws.queue;
  if (accumulate) drive_rows<Start::kC>(queue, m, n, k, a, lda, b, /*sp=*/ldb, /*sj=*/1, c, ldc);
  else drive_rows<Start::kZero>(queue, m, n, k, a, lda, b, /*sp=*/ldb, /*sj=*/1, c, ldc);
}

void gemm_tn(const KernelScratch& ws, Index m, Index n, Index k, const float* a, Index lda,
             const float* b, Index ldb, float* c, Index ldc, TnOut out, const float* y, Index ldy) {
  // bᵀ (n×k) and cᵀ (n×m), leading dimension n rounded up to whole vectors.
  const Index ldt = round_to_lanes(n);
  float* bt = ws.operand;
  float* ct = ws.result;
  transpose<Out::kStore>(k, n, b, ldb, bt, ldt);
  // cᵀ = bᵀ · a: vectors along the batch (n), a(p, i) broadcast in place.
  drive_transposed<Start::kZero>(*ws.queue, n, m, k, bt, ldt, a, /*sp=*/1, /*sj=*/lda, ct, ldt);
  switch (out) {
    case TnOut::kAdd: transpose<Out::kAdd>(n, m, ct, ldt, c, ldc); break;
    case TnOut::kAssign: transpose<Out::kStore>(n, m, ct, ldt, c, ldc); break;
    case TnOut::kAssignReluMasked: transpose<Out::kReluMask>(n, m, ct, ldt, c, ldc, y, ldy); break;
  }
}
