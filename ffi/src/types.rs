//! `#[repr(C)]` types shared by the whole ABI, with compile-time layout checks.

use ssmlp_core::linalg::{Mat6, C64};

/// A complex double, `{ re, im }`: the layout of C99 `double _Complex` and Fortran
/// `complex(c_double_complex)`. Only ever passed behind a pointer.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SsmlpComplex {
    /// Real part.
    pub re: f64,
    /// Imaginary part.
    pub im: f64,
}

/// A complex 6×6 matrix in ship axes, row-major: `m[j][k]` is force j per unit displacement
/// k (DOF order surge, sway, heave, roll, pitch, yaw; SI units).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SsmlpMat6 {
    /// The entries.
    pub m: [[SsmlpComplex; 6]; 6],
}

/// Details of a failure, written (when the pointer is not NULL) by functions that take one.
/// No global "last error": the caller owns this.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SsmlpDiagnostics {
    /// The status the call returned.
    pub status: i32,
    /// 1-based position of the offending argument in the call, 0 if none.
    pub arg_index: u32,
    /// Index within that argument (array element, matrix entry row*6+col, pivot column…).
    pub index: u32,
    /// Padding, written 0 (every byte of the struct is defined).
    pub reserved: u32,
    /// The offending value (NaN where there is none).
    pub value: f64,
}

const _: () = assert!(core::mem::size_of::<SsmlpComplex>() == 16);
const _: () = assert!(core::mem::size_of::<SsmlpMat6>() == 576);
const _: () = assert!(core::mem::size_of::<SsmlpComplex>() == core::mem::size_of::<C64>());
const _: () = assert!(core::mem::align_of::<SsmlpComplex>() == core::mem::align_of::<C64>());
const _: () = assert!(core::mem::size_of::<SsmlpDiagnostics>() == 24);

impl From<C64> for SsmlpComplex {
    fn from(c: C64) -> Self {
        SsmlpComplex { re: c.re, im: c.im }
    }
}

impl From<SsmlpComplex> for C64 {
    fn from(c: SsmlpComplex) -> Self {
        C64::new(c.re, c.im)
    }
}

impl From<&Mat6> for SsmlpMat6 {
    fn from(a: &Mat6) -> Self {
        SsmlpMat6 {
            m: core::array::from_fn(|i| core::array::from_fn(|j| a[i][j].into())),
        }
    }
}

impl From<&SsmlpMat6> for Mat6 {
    fn from(a: &SsmlpMat6) -> Self {
        core::array::from_fn(|i| core::array::from_fn(|j| a.m[i][j].into()))
    }
}
