//! The `export_fmi2!` macro: the 44 symbols, made from the function table.

/// Emits the 44 FMI 2.0 symbols of Model Exchange and Co-Simulation for a model type.
///
/// Invoke it once, in the cdylib crate of an FMU, behind the feature that builds the FMU
/// (two FMUs linked into one binary would otherwise share `fmi2DoStep`). The symbols are made
/// from [`fmi2_function_table!`](fmi2_abi::fmi2_function_table), the one place their
/// signatures are written: each is an `unsafe extern "C"` function of the standard's
/// signature that forwards to the generic function of this module of the same name.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        const _: () = {
            use $crate::abi::*;
            use $crate::ffi as f;
            type Fmu = $model;
            $crate::abi_table!($crate::export_fmi2_symbols);
        };
    };
}

/// From the table: one `#[no_mangle]` symbol per row, forwarding to `ffi::<rust name>`.
#[doc(hidden)]
#[macro_export]
macro_rules! export_fmi2_symbols {
    ($($name:ident $rust:ident ($($arg:ident: $ty:ty),* $(,)?) -> $ret:ty;)*) => {
        $(
            #[doc = concat!("`", stringify!($name), "`: see the FMI 2.0 standard.")]
            ///
            /// # Safety
            /// The importer keeps the standard's pointer contract (`fmi2_export::ffi`).
            #[unsafe(no_mangle)]
            #[allow(unused_unsafe)]
            pub unsafe extern "C" fn $name($($arg: $ty),*) -> $ret {
                // SAFETY: the caller's contract, forwarded.
                unsafe { f::$rust::<Fmu>($($arg),*) }
            }
        )*
    };
}
