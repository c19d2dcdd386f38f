//! The variable tables of a model: [`Fmu`], an [`FmuModel`] with its FMI 2.0 table
//! ([`VariableTable`], scalars) and its FMI 3.0 table ([`Table3`], arrays), each built once per
//! process from the model's parameter, input and output tables. Everything generic in the FMI
//! layer that reads variables (get/set dispatch, the XML, the guard) is generic over [`Fmu`];
//! a model gets it with [`crate::fmu_tables!`].

use super::fmi3::variables::Table3;
use super::model::FmuModel;
use super::variables::VariableTable;

/// A model exported as an FMU: the [`FmuModel`] and its variable tables (statics of the
/// implementation, see [`crate::fmu_tables!`]).
pub trait Fmu: FmuModel {
    /// The FMI 2.0 variable table and GUID cache of this model.
    fn table() -> &'static VariableTable<Self>;
    /// The FMI 3.0 variable table and instantiation-token cache of this model (derived from
    /// [`Self::table`]).
    fn table3() -> &'static Table3<Self>;
}

/// `impl Fmu for $model`: both tables as `OnceLock` statics, built on first use. A table
/// that cannot be built (a duplicate value reference or name) stops the process with the
/// reason, at the first use of the table (every test, `fmu-build`).
#[macro_export]
macro_rules! fmu_tables {
    ($model:ty) => {
        impl $crate::fmi::tables::Fmu for $model {
            fn table() -> &'static $crate::fmi::variables::VariableTable<Self> {
                static TABLE: ::std::sync::OnceLock<$crate::fmi::variables::VariableTable<$model>> =
                    ::std::sync::OnceLock::new();
                TABLE.get_or_init($crate::fmi::variables::VariableTable::build)
            }
            fn table3() -> &'static $crate::fmi::fmi3::variables::Table3<Self> {
                static TABLE: ::std::sync::OnceLock<$crate::fmi::fmi3::variables::Table3<$model>> =
                    ::std::sync::OnceLock::new();
                TABLE.get_or_init(|| {
                    $crate::fmi::fmi3::variables::Table3::build(
                        <$model as $crate::fmi::tables::Fmu>::table(),
                    )
                })
            }
        }
    };
}
