//! The C allocator's settings for a run.

/// Keeps memory freed by one stage of a run for the next. By default glibc
/// maps each block over 128 KiB (its threshold then rising with the blocks
/// freed) straight from the kernel and unmaps it when freed, so every stage of
/// a mesh read (weld tables, face arrays, edge buckets) touched fresh pages,
/// each a page fault with the kernel zeroing it. With blocks up to 32 MiB (the
/// most glibc allows) taken from its heap, and the heap's top kept, the next
/// stage reuses them: a 1 000 000-panel `.gdf` took 42 800 page faults and now
/// 28 300; `hydro hull` takes 8–11 % less time at 1 000 000 panels and 12–22 %
/// less at 100 000 (README, Speed). Start-up is unchanged, where a replacement
/// allocator (mimalloc, tried) added 0.2 ms to every run. `hydro` is a short
/// process: memory not handed back is handed back at its exit.
pub fn keep_freed_memory() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    {
        unsafe extern "C" {
            fn mallopt(param: i32, value: i32) -> i32;
        }
        const M_TRIM_THRESHOLD: i32 = -1;
        const M_MMAP_THRESHOLD: i32 = -3;
        // SAFETY: `mallopt` only sets the allocator's parameters (glibc's
        // documented interface, declared as in <malloc.h>); it is called at
        // start, before any other thread exists. A refusal (return 0) leaves
        // the defaults, which are correct, only slower.
        unsafe {
            mallopt(M_MMAP_THRESHOLD, 32 << 20);
            mallopt(M_TRIM_THRESHOLD, 1 << 30);
        }
    }
}
