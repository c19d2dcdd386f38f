//! Parameters whose value is one of a fixed set: [`ChoiceEnum`], the one declaration of a
//! choice (code, label, description) from which the parameter tables
//! ([`super::table::ParameterKind::Choice`]), the FMI XML, the CLI's value lists and the docs
//! follow; [`choice_enum!`] declares such an enum and [`super::table`]'s `choice_parameter!` its table entry.

/// One named value of an Integer parameter (FMI Integer code, config label).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Choice {
    pub code: i32,
    pub label: &'static str,
    pub description: &'static str,
}

/// A parameter whose value is one of a fixed set ([`choice_enum!`] implements it): **the one
/// declaration** of its variants — FMI Integer/Enumeration code, label (CLI value, config
/// string, serde name, FMI 3 enumeration item), description — from which the parameter
/// table's [`super::table::ParameterKind::Choice`], the FMI XML, the CLI's value lists and the docs follow.
pub trait ChoiceEnum: Copy + PartialEq + std::fmt::Debug + 'static {
    /// Every variant, in the order of [`Self::CHOICES`].
    const VARIANTS: &'static [Self];
    /// Code, label and description of every variant.
    const CHOICES: &'static [Choice];
    /// The variant of a parameter left at its default.
    const DEFAULT: Self;
    /// Code, label and description of this variant.
    fn choice(self) -> &'static Choice {
        let i = Self::VARIANTS.iter().position(|v| *v == self).unwrap_or(0);
        &Self::CHOICES[i]
    }
    /// The FMI code.
    fn code(self) -> i32 {
        self.choice().code
    }
    /// The label.
    fn label(self) -> &'static str {
        self.choice().label
    }
    /// The variant of an FMI code.
    fn from_code(code: i32) -> Option<Self> {
        Self::CHOICES
            .iter()
            .position(|c| c.code == code)
            .map(|i| Self::VARIANTS[i])
    }
    /// The variant of a label.
    fn from_label(label: &str) -> Option<Self> {
        Self::CHOICES
            .iter()
            .position(|c| c.label == label)
            .map(|i| Self::VARIANTS[i])
    }
}

/// Declares a [`ChoiceEnum`]: the enum (`#[repr(i32)]`, discriminant = FMI code, serde name =
/// label, `Default` = the variant after `default`) and its [`ChoiceEnum`] impl.
///
/// ```ignore
/// choice_enum! {
///     /// Doc of the enum.
///     pub enum Gravity default Uniform {
///         /// Doc of the variant.
///         Uniform = 1, "uniform", "uniform field";
///         Gradient = 2, "gradient", "point-mass gravity";
///     }
/// }
/// ```
macro_rules! choice_enum {
    (
        $(#[$meta:meta])*
        $vis:vis enum $name:ident default $default:ident {
            $(
                $(#[$vmeta:meta])*
                $variant:ident = $code:literal, $label:literal, $description:literal;
            )+
        }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
        #[repr(i32)]
        $vis enum $name {
            $(
                $(#[$vmeta])*
                #[serde(rename = $label)]
                $variant = $code,
            )+
        }
        impl $crate::model::choice::ChoiceEnum for $name {
            const VARIANTS: &'static [Self] = &[$(Self::$variant),+];
            const CHOICES: &'static [$crate::model::choice::Choice] = &[$(
                $crate::model::choice::Choice { code: $code, label: $label, description: $description }
            ),+];
            const DEFAULT: Self = Self::$default;
        }
        impl Default for $name {
            fn default() -> Self {
                <Self as $crate::model::choice::ChoiceEnum>::DEFAULT
            }
        }
    };
}
pub(crate) use choice_enum;
