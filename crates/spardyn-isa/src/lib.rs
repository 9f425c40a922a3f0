//! The instruction set of the hot loops, chosen when they run.
//!
//! A stock build targets baseline x86-64: SSE2, two doubles a register, no fused multiply-add.
//! A function defined through [`multiversion!`] is compiled three times: for the build's target,
//! for AVX2 with FMA (four doubles a register, `a b + c` in one instruction) and for AVX-512F
//! (eight), and runs the build of the calling thread ([`InstructionSet::current`]): the one a
//! caller chose for the work it scopes with [`InstructionSet::run`], else the best the processor
//! has. This crate reads no setting of its own: a front end that takes a choice (an argument, an
//! environment variable) passes it down, and the simulation applies it on each thread it runs
//! on. Its body is generic over the [`MulAdd`] it may fuse with.
//!
//! The builds compute the same formulas in the same order, lane for lane (the irregular sea
//! lays its components out in blocks of [`LANES`], the Morison strips and the mooring lines
//! are taken likewise, whatever the build); the AVX2 and AVX-512 ones
//! give the same bits, and differ from the baseline in the rounding of the fused
//! multiply-adds only (one rounding instead of two, a relative 1e-16 per operation). A given
//! machine and choice always take the same build, so its results do not depend on the thread
//! count.
//!
//! [`fastmath`] has the `exp`, `sin_cos` and `cos` such loops call: libm's are calls, which
//! keep a loop scalar.

pub mod fastmath;

use std::cell::Cell;
use std::fmt;
use std::sync::OnceLock;

/// Doubles per block of a `multiversion!` loop: one AVX-512 register, two AVX2 or four SSE2
/// registers. The same in every build, so that all sum the same terms in the same order.
pub const LANES: usize = 8;

/// One block of a `multiversion!` loop.
pub type Lanes = [f64; LANES];

/// `0, 1, ..., LANES - 1`: the lanes' offsets in a block of points.
pub const LANE_OFFSETS: Lanes = {
    let mut offsets = [0.0; LANES];
    let mut l = 0;
    while l < LANES {
        offsets[l] = l as f64;
        l += 1;
    }
    offsets
};

/// The sum of the lanes by halves (lane `l` plus lane `l + 4`, then `l + 2`, then `l + 1`): three
/// vector additions instead of seven dependent scalar ones, in the same order in every build.
#[inline(always)]
pub fn lane_total(lanes: &Lanes) -> f64 {
    // No closure (`multiversion!`).
    let quarter = [
        lanes[0] + lanes[4],
        lanes[1] + lanes[5],
        lanes[2] + lanes[6],
        lanes[3] + lanes[7],
    ];
    let pair = [quarter[0] + quarter[2], quarter[1] + quarter[3]];
    pair[0] + pair[1]
}

/// `a b + c`, with one rounding or two.
pub trait MulAdd {
    fn mul_add(a: f64, b: f64, c: f64) -> f64;
}

/// A multiplication and an addition, unless the whole build enables FMA (`-C
/// target-feature=+fma` or a `-C target-cpu` that has it): `f64::mul_add` without the
/// instruction is a libm call.
pub struct Separate;

/// The fused multiply-add instruction (only inside a function compiled with FMA enabled).
pub struct Fused;

impl MulAdd for Separate {
    #[inline(always)]
    fn mul_add(a: f64, b: f64, c: f64) -> f64 {
        if cfg!(target_feature = "fma") {
            a.mul_add(b, c)
        } else {
            a * b + c
        }
    }
}

impl MulAdd for Fused {
    #[inline(always)]
    fn mul_add(a: f64, b: f64, c: f64) -> f64 {
        a.mul_add(b, c)
    }
}

/// The builds of a `multiversion!` function.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum InstructionSet {
    /// The build's own target (baseline x86-64: SSE2).
    Baseline,
    /// AVX2 and FMA: four doubles a register.
    Avx2,
    /// AVX-512F (with AVX2 and FMA): eight doubles a register.
    Avx512,
}

thread_local! {
    /// The build this thread runs, if set by [`InstructionSet::run`].
    static CHOSEN: Cell<Option<InstructionSet>> = const { Cell::new(None) };
}

impl InstructionSet {
    /// The builds from the slowest to the fastest.
    pub const ALL: [Self; 3] = [Self::Baseline, Self::Avx2, Self::Avx512];

    /// The build the calls on this thread run: the one [`InstructionSet::run`] set, else
    /// [`InstructionSet::best`].
    #[must_use]
    #[inline]
    pub fn current() -> Self {
        CHOSEN.with(Cell::get).unwrap_or_else(Self::best)
    }

    /// The fastest build the processor has (detected once per process).
    #[must_use]
    pub fn best() -> Self {
        static BEST: OnceLock<InstructionSet> = OnceLock::new();
        *BEST.get_or_init(Self::detect)
    }

    /// The build called `name` ([`InstructionSet::name`]), if there is one.
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|isa| isa.name() == name)
    }

    /// `"baseline"`, `"avx2"` or `"avx512"`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Baseline => "baseline",
            Self::Avx2 => "avx2",
            Self::Avx512 => "avx512",
        }
    }

    /// Whether the processor has this build's instructions.
    #[must_use]
    pub fn is_supported(self) -> bool {
        self <= Self::best()
    }

    /// `f()` with this build on this thread (the previous one restored after, even if `f`
    /// panics), or `None` if the processor does not support it.
    pub fn run<R>(self, f: impl FnOnce() -> R) -> Option<R> {
        /// Puts the previous build back when dropped.
        struct Restore(Option<InstructionSet>);
        impl Drop for Restore {
            fn drop(&mut self) {
                CHOSEN.with(|chosen| chosen.set(self.0));
            }
        }
        if !self.is_supported() {
            return None;
        }
        let _restore = Restore(CHOSEN.with(|chosen| chosen.replace(Some(self))));
        Some(f())
    }

    fn detect() -> Self {
        #[cfg(target_arch = "x86_64")]
        {
            use std::arch::is_x86_feature_detected as has;
            if has!("avx512f") && has!("avx2") && has!("fma") {
                return Self::Avx512;
            }
            if has!("avx2") && has!("fma") {
                return Self::Avx2;
            }
        }
        Self::Baseline
    }
}

/// The best build the processor has.
impl Default for InstructionSet {
    fn default() -> Self {
        Self::best()
    }
}

impl fmt::Display for InstructionSet {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// `multiversion! { fn name<M, const C: bool, ...>(arguments) -> R { body } }` defines
/// `name::<C, ...>(arguments)`, which runs `body` compiled for AVX2 and FMA with `M` =
/// [`Fused`] where the processor has them, and for the build's target with `M` = [`Separate`]
/// elsewhere. Each build is a function of its own (`#[inline(never)]`), so that reference
/// arguments keep their distinctness for the vectorizer; the body's callees must be
/// `#[inline(always)]` to be compiled into it, and its arithmetic kept out of closures: one
/// left out of line is compiled without the build's features (`f64::mul_add` there is a call).
#[macro_export]
macro_rules! multiversion {
    (
        $(#[$attribute:meta])*
        $visibility:vis fn $name:ident<$M:ident $(, const $C:ident: $CT:ty)* $(,)?>(
            $($argument:ident: $type:ty),* $(,)?
        ) $(-> $result:ty)? $body:block
    ) => {
        $(#[$attribute])*
        #[inline]
        #[allow(clippy::too_many_arguments)]
        $visibility fn $name<$(const $C: $CT),*>($($argument: $type),*) $(-> $result)? {
            #[inline(always)]
            #[allow(clippy::too_many_arguments)]
            fn body<$M: $crate::MulAdd $(, const $C: $CT)*>(
                $($argument: $type),*
            ) $(-> $result)? $body

            #[inline(never)]
            #[allow(clippy::too_many_arguments)]
            fn baseline<$(const $C: $CT),*>($($argument: $type),*) $(-> $result)? {
                body::<$crate::Separate $(, $C)*>($($argument),*)
            }

            #[cfg(target_arch = "x86_64")]
            #[target_feature(enable = "avx2,fma")]
            #[inline(never)]
            #[allow(clippy::too_many_arguments)]
            fn avx2_fma<$(const $C: $CT),*>($($argument: $type),*) $(-> $result)? {
                body::<$crate::Fused $(, $C)*>($($argument),*)
            }

            #[cfg(target_arch = "x86_64")]
            #[target_feature(enable = "avx512f,avx2,fma")]
            #[inline(never)]
            #[allow(clippy::too_many_arguments)]
            fn avx512<$(const $C: $CT),*>($($argument: $type),*) $(-> $result)? {
                body::<$crate::Fused $(, $C)*>($($argument),*)
            }

            match $crate::InstructionSet::current() {
                // SAFETY: `current` is a build the processor has its features for (`best`, or
                // one `run` accepted after `is_supported`).
                #[cfg(target_arch = "x86_64")]
                #[allow(unsafe_code)]
                $crate::InstructionSet::Avx512 => unsafe { avx512::<$($C),*>($($argument),*) },
                // SAFETY: as above.
                #[cfg(target_arch = "x86_64")]
                #[allow(unsafe_code)]
                $crate::InstructionSet::Avx2 => unsafe { avx2_fma::<$($C),*>($($argument),*) },
                _ => baseline::<$($C),*>($($argument),*),
            }
        }
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    multiversion! {
        /// `a b + c` by the build's multiply-add.
        fn multiply_add<M>(a: f64, b: f64, c: f64) -> f64 {
            M::mul_add(a, b, c)
        }
    }

    #[test]
    fn each_supported_build_runs_with_its_own_multiply_add() {
        // (1 + 2^-30)(1 - 2^-30) - 1 = -2^-60 exactly; two roundings give 0.
        let (a, b) = (1.0 + 2f64.powi(-30), 1.0 - 2f64.powi(-30));
        let fused = -(2f64.powi(-60));
        let separate = if cfg!(target_feature = "fma") {
            fused
        } else {
            0.0
        };
        for isa in InstructionSet::ALL {
            let value = isa.run(|| {
                assert_eq!(InstructionSet::current(), isa);
                multiply_add(a, b, -1.0)
            });
            match (isa, value) {
                (_, None) => assert!(!isa.is_supported()),
                (InstructionSet::Baseline, Some(v)) => assert_eq!(v, separate),
                (_, Some(v)) => assert_eq!(v, fused, "{isa:?}"),
            }
        }
        assert!(InstructionSet::Baseline.is_supported());
        let names = InstructionSet::ALL.map(InstructionSet::name);
        assert_eq!(names, ["baseline", "avx2", "avx512"]);
        for isa in InstructionSet::ALL {
            assert_eq!(InstructionSet::from_name(isa.name()), Some(isa));
            assert_eq!(isa.to_string(), isa.name());
        }
        assert_eq!(InstructionSet::from_name("AVX2"), None);
    }

    #[test]
    fn the_default_is_the_best_build_and_a_run_scopes_a_choice_to_its_thread() {
        assert!(InstructionSet::best().is_supported());
        assert_eq!(InstructionSet::default(), InstructionSet::best());
        assert_eq!(InstructionSet::current(), InstructionSet::best());
        InstructionSet::Baseline.run(|| {
            assert_eq!(InstructionSet::current(), InstructionSet::Baseline);
            let elsewhere = std::thread::spawn(InstructionSet::current).join().unwrap();
            assert_eq!(elsewhere, InstructionSet::best());
        });
    }

    #[test]
    fn the_build_is_restored_after_a_run() {
        let before = InstructionSet::current();
        InstructionSet::Baseline.run(|| {
            InstructionSet::Baseline.run(|| ());
            assert_eq!(InstructionSet::current(), InstructionSet::Baseline);
        });
        assert_eq!(InstructionSet::current(), before);
        let panicked = std::panic::catch_unwind(|| {
            InstructionSet::Baseline.run(|| panic!("inside a run"));
        });
        assert!(panicked.is_err());
        assert_eq!(InstructionSet::current(), before);
    }
}
