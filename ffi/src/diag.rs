//! The caller's optional diagnostics, wrapped once per call by `crate::ptr::enter`: after
//! that, reporting an error or a success is safe code.

use crate::status::SsmlpStatus;
use crate::types::SsmlpDiagnostics;
use ssmlp_core::{Error, Field};

/// Where this call reports: the caller's `SsmlpDiagnostics`, or nowhere (NULL).
#[derive(Clone, Copy)]
pub(crate) struct Diag(*mut SsmlpDiagnostics);

impl Diag {
    /// Wrap `p`.
    ///
    /// Pointers: `p` must be NULL or aligned and valid for writes of one `SsmlpDiagnostics` for as long
    /// as the wrapper is used.
    pub(crate) unsafe fn new(p: *mut SsmlpDiagnostics) -> Diag {
        Diag(p)
    }

    fn write(self, status: SsmlpStatus, arg_index: u32, index: u32, value: f64) -> SsmlpStatus {
        if !self.0.is_null() {
            // SAFETY: non-NULL, aligned and writable per the contract of `new`.
            unsafe {
                self.0.write(SsmlpDiagnostics {
                    reserved: 0,
                    status: status as i32,
                    arg_index,
                    index,
                    value,
                })
            };
        }
        status
    }

    /// Success: clear the diagnostics.
    pub(crate) fn succeed(self) -> SsmlpStatus {
        self.write(SsmlpStatus::Ok, 0, 0, f64::NAN)
    }

    /// A NULL required argument at 1-based position `arg`.
    pub(crate) fn null(self, arg: u32) -> SsmlpStatus {
        self.write(SsmlpStatus::NullArgument, arg, 0, f64::NAN)
    }

    /// A status that names a member of a struct argument: the argument's position, the
    /// member's place in the struct (`index`) and a value (a count, a capacity, an address).
    pub(crate) fn refuse_member(
        self,
        status: SsmlpStatus,
        arg: u32,
        member: u32,
        value: f64,
    ) -> SsmlpStatus {
        self.write(status, arg, member, value)
    }

    /// A status that names an argument with a value (a count, a capacity, an address).
    pub(crate) fn refuse(self, status: SsmlpStatus, arg: u32, value: f64) -> SsmlpStatus {
        self.write(status, arg, 0, value)
    }

    /// A core error as a status; `arg_of` gives the 1-based position of the parameter that
    /// holds a field in the calling function.
    pub(crate) fn fail(self, err: Error, arg_of: impl Fn(Field) -> u32) -> SsmlpStatus {
        let (status, arg, index, value) = match err {
            Error::Invalid {
                field,
                index,
                value,
            } => (SsmlpStatus::for_field(field), arg_of(field), index, value),
            Error::Unsupported { field, value } => {
                (SsmlpStatus::Unsupported, arg_of(field), 0, value)
            }
            Error::NoConvergence { index } => (SsmlpStatus::NoConvergence, 0, index, f64::NAN),
            // Finite inputs whose results are not: a caller error, named by its field.
            Error::OutOfRange { field, value } => {
                (SsmlpStatus::for_field(field), arg_of(field), 0, value)
            }
            Error::ReactionOutsideContact { x, .. } => {
                (SsmlpStatus::ReactionOutsideContact, 0, 0, x)
            }
            Error::NotAground { reaction } => (SsmlpStatus::NotAground, 0, 0, reaction),
            Error::SectionUnresolved { residual } => {
                (SsmlpStatus::SectionUnresolved, 0, 0, residual)
            }
            Error::Singular {
                column,
                relative_pivot,
            } => (
                SsmlpStatus::Singular,
                arg_of(Field::MatrixEntry),
                column,
                relative_pivot,
            ),
        };
        self.write(status, arg, index, value)
    }

    /// A core error blamed on one argument, whatever its field.
    pub(crate) fn fail_at(self, err: Error, arg: u32) -> SsmlpStatus {
        self.fail(err, |_| arg)
    }
}

/// Write `v` on success, else report.
///
/// Pointers: `out` must be non-NULL and writable.
pub(crate) unsafe fn finish<T>(
    r: ssmlp_core::Result<T>,
    out: *mut T,
    diag: Diag,
    arg: impl Fn(ssmlp_core::Field) -> u32,
) -> SsmlpStatus {
    match r {
        Ok(v) => {
            // SAFETY: forwarded contract.
            unsafe { out.write(v) };
            diag.succeed()
        }
        Err(e) => diag.fail(e, arg),
    }
}
