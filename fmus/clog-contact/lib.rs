//! The ClogContact FMU: the FMI 2.0 C API over [`clog_contact::ClogContact`].
#![allow(non_snake_case)]
fmu_src::export_fmu!(clog_contact::ClogContact);
