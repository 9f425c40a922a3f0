//! Buffers for long time histories, backed by transparent huge pages where Linux offers them.
//!
//! A run's histories are written once, front to back, into memory fresh from the kernel, and
//! each 4 KiB page costs a fault on first touch: 14 MB took 9.1 ms on the development machine
//! (an AMD EPYC Zen 3 VM), against 0.5 ms in 2 MiB pages, about the work of 10,000 time steps
//! (docs/performance-history.md). Where transparent huge pages are enabled only on request
//! (`madvise`, the default of most distributions), [`history_buffer`] asks for them on Linux;
//! on other systems it is `Vec::with_capacity`.
//!
//! The advice is best effort and stays with the address range: a kernel without transparent
//! huge pages refuses it (the memory is then mapped as it would have been), and if the
//! allocator later reuses the range for other buffers (glibc serves allocations of up to
//! 32 MiB from its heap once one of that size was freed), they may be mapped in huge pages too:
//! at most one 2 MiB page of memory more than they touch each. 2 MiB is x86-64's huge page;
//! elsewhere the advice applies to whatever the kernel's huge pages are, or to none.

/// The size of a huge page, and of the alignment the kernel needs to map one (bytes).
const HUGE_PAGE: usize = 2 << 20;

/// An empty `Vec` with room for `len` values. On Linux, at 2 MiB and more, its capacity has one
/// huge page to spare, so that the page holding the last value lies inside the allocation and
/// can be a huge one too, and the kernel is advised to back the allocation's 2 MiB-aligned
/// part with huge pages (`madvise(MADV_HUGEPAGE)`), which changes how pages are mapped, never
/// their contents.
#[cfg(target_os = "linux")]
pub fn history_buffer<T>(len: usize) -> Vec<T> {
    let size = size_of::<T>();
    if size == 0 || len.saturating_mul(size) < HUGE_PAGE {
        return Vec::with_capacity(len);
    }
    let buffer: Vec<T> = Vec::with_capacity(len.saturating_add(HUGE_PAGE / size));
    let start = buffer.as_ptr().cast::<u8>();
    // An allocation spans at most isize::MAX bytes: the product does not overflow.
    let bytes = buffer.capacity() * size;
    if let Some((offset, length)) = aligned_interior(start.addr(), bytes) {
        // SAFETY: `[offset, offset + length)` lies inside the buffer's allocation
        // (`aligned_interior`), and MADV_HUGEPAGE changes neither the mapping's contents nor
        // its permissions. Its result is not needed: refused advice leaves the mapping as it
        // was.
        #[allow(unsafe_code)]
        unsafe {
            libc::madvise(
                start.wrapping_add(offset).cast_mut().cast(),
                length,
                libc::MADV_HUGEPAGE,
            );
        }
    }
    buffer
}

#[cfg(not(target_os = "linux"))]
pub fn history_buffer<T>(len: usize) -> Vec<T> {
    Vec::with_capacity(len)
}

/// The whole huge pages inside `[start, start + bytes)`: their offset from `start` and their
/// total length (bytes), `None` for none.
fn aligned_interior(start: usize, bytes: usize) -> Option<(usize, usize)> {
    let first = start.checked_next_multiple_of(HUGE_PAGE)?;
    let end = start.checked_add(bytes)? / HUGE_PAGE * HUGE_PAGE;
    (end > first).then(|| (first - start, end - first))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_advice_covers_the_whole_huge_pages_inside_the_buffer_only() {
        const H: usize = HUGE_PAGE;
        // From an aligned start, every whole page; from just past one, the next ones.
        assert_eq!(aligned_interior(4 * H, 3 * H), Some((0, 3 * H)));
        assert_eq!(aligned_interior(4 * H, 3 * H - 1), Some((0, 2 * H)));
        assert_eq!(aligned_interior(4 * H + 16, 3 * H), Some((H - 16, 2 * H)));
        // A buffer within one page, or across one boundary without a whole page: none.
        assert_eq!(aligned_interior(4 * H + 16, H), None);
        assert_eq!(aligned_interior(4 * H + 16, 2 * H - 32), None);
        // At the top of the address space: none rather than an overflow.
        assert_eq!(aligned_interior(usize::MAX - 16, 64), None);
        assert_eq!(aligned_interior(usize::MAX / H * H - H, usize::MAX), None);
    }

    #[test]
    fn a_history_buffer_has_room_for_its_values() {
        for len in [0, 1, 1000, HUGE_PAGE / 8 - 1] {
            let buffer = history_buffer::<f64>(len);
            assert!(buffer.is_empty() && buffer.capacity() >= len, "{len}");
            assert!(buffer.capacity() < len + HUGE_PAGE / 8, "{len}");
        }
        for len in [HUGE_PAGE / 8, 432_006] {
            let mut buffer = history_buffer::<f64>(len);
            assert!(buffer.capacity() >= len, "{len}");
            #[cfg(target_os = "linux")]
            assert!(buffer.capacity() >= len + HUGE_PAGE / 8, "{len}");
            // Written and read back as any Vec.
            buffer.extend((0..len).map(|i| i as f64));
            assert_eq!(buffer[len - 1], (len - 1) as f64);
        }
        // A zero-sized type takes no memory, nor any advice.
        let units = history_buffer::<()>(HUGE_PAGE);
        assert!(units.capacity() >= HUGE_PAGE);
    }
}
