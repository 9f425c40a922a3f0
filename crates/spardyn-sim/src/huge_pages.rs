//! Buffers for long time histories, backed by transparent huge pages where Linux offers them.
//!
//! A run's histories are written once, front to back, into memory fresh from the kernel, and
//! each 4 KiB page costs a fault on first touch: 14 MB took 9.1 ms on the 2026 benchmark VM,
//! against 0.5 ms in 2 MiB pages (benches/README.md, "Tenth pass"), about the work of 10,000
//! time steps. Where transparent huge pages are enabled only on request (`madvise`, the
//! default of most distributions), [`history_buffer`] asks for them; elsewhere, and on other
//! systems, it is `Vec::with_capacity`.

/// The size of a huge page, and of the alignment the kernel needs to map one (bytes).
const HUGE_PAGE: usize = 2 << 20;

/// An empty `Vec` with room for `len` values. At 2 MiB and more, its capacity has one huge
/// page to spare, so that the page holding the last value lies inside the allocation and can
/// be a huge one too, and the kernel is advised to back the allocation's 2 MiB-aligned part
/// with huge pages (`madvise(MADV_HUGEPAGE)`), which only changes how pages are mapped, never
/// their contents.
pub fn history_buffer<T>(len: usize) -> Vec<T> {
    let size = size_of::<T>().max(1);
    let wanted = len.saturating_mul(size);
    if wanted < HUGE_PAGE {
        return Vec::with_capacity(len);
    }
    let buffer: Vec<T> = Vec::with_capacity(len.saturating_add(HUGE_PAGE / size));
    advise_huge_pages(buffer.as_ptr().addr(), buffer.capacity() * size);
    buffer
}

/// Advises the kernel to map the 2 MiB-aligned pages inside `[start, start + bytes)` huge. The
/// advice is best effort: its result is not needed (a kernel without transparent huge pages
/// refuses it, and the memory is mapped as it would have been).
#[cfg(target_os = "linux")]
fn advise_huge_pages(start: usize, bytes: usize) {
    let first = start.next_multiple_of(HUGE_PAGE);
    let end = (start + bytes) / HUGE_PAGE * HUGE_PAGE;
    if end > first {
        // SAFETY: `[first, end)` lies inside one live allocation of the caller's, and
        // MADV_HUGEPAGE changes neither the mapping's contents nor its permissions.
        #[allow(unsafe_code)]
        unsafe {
            libc::madvise(
                std::ptr::with_exposed_provenance_mut(first),
                end - first,
                libc::MADV_HUGEPAGE,
            );
        }
    }
}

#[cfg(not(target_os = "linux"))]
fn advise_huge_pages(_start: usize, _bytes: usize) {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_history_buffer_has_room_for_its_values_and_a_huge_page_to_spare() {
        for len in [0, 1, 1000, HUGE_PAGE / 8 - 1] {
            let buffer = history_buffer::<f64>(len);
            assert!(buffer.is_empty() && buffer.capacity() >= len, "{len}");
            assert!(buffer.capacity() < len + HUGE_PAGE / 8, "{len}");
        }
        for len in [HUGE_PAGE / 8, 432_006] {
            let mut buffer = history_buffer::<f64>(len);
            assert!(buffer.capacity() >= len + HUGE_PAGE / 8, "{len}");
            // Written and read back as any Vec.
            buffer.extend((0..len).map(|i| i as f64));
            assert_eq!(buffer[len - 1], (len - 1) as f64);
        }
    }
}
