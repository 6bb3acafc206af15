//! CPU feature detection, read once per process.

/// Whether the AVX2 variants of the hot stages may be used. Each such stage is the same
/// Rust code compiled twice (baseline x86-64 and AVX2, chosen when the state snapshot is
/// built), or an AVX2 kernel in intrinsics beside the portable code it is tested against;
/// without fused multiply-add the results are bit-identical, only wider (the one exception,
/// the fast texture stage's log2, is in docs/ARCHITECTURE.md).
#[inline]
pub fn use_avx2() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        // Read once: the environment lookup cost a measurable share of small draws (one
        // snapshot per glBitmap).
        static ON: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
        *ON.get_or_init(|| std::is_x86_feature_detected!("avx2") && std::env::var_os("SOFTGL_NO_SIMD").is_none())
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}
