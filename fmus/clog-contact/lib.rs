//! The ClogContact FMU: the FMI 2.0 C API over [`clog_contact::ClogContact`].
#![allow(non_snake_case)]
pub use clog_contact::ClogContact;
fmu_src::export_fmu!(ClogContact);
