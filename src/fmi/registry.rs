//! Which model this library serves. The same compiled code is packaged into every `.fmu` as
//! `binaries/linux64/<modelIdentifier>.so` and `binaries/win64/<modelIdentifier>.dll`; at
//! `fmi2Instantiate` the library asks the loader for its own file name
//! ([`super::platform::own_library_path`]), and the stem names the model. So each `.fmu`
//! accepts exactly its own GUID. A library under another name (the crate's
//! `libur10e_fmu.so`, as used in development) accepts the GUID of any of its models.

use super::instance::{Instance, Interface, Slave, Standard};
use super::logger::Logger;
use crate::export::guid::{instantiation_token, interface_guid};
use crate::models::variables::ModelInfo;
use crate::models::{all_infos, visit_all, Model, ModelVisitor};
use std::sync::OnceLock;

/// The GUID the runtime accepts for a model: export's rule over the declarations
/// ([`interface_guid`], the same function that writes the `guid` attribute of
/// modelDescription.xml), computed once per process for every model.
pub fn guid_of(info: &ModelInfo) -> &'static str {
    static GUIDS: OnceLock<Vec<(&'static str, String)>> = OnceLock::new();
    GUIDS
        .get_or_init(|| {
            all_infos()
                .into_iter()
                .map(|i| (i.identifier, interface_guid(i)))
                .collect()
        })
        .iter()
        .find(|(id, _)| *id == info.identifier)
        .map(|(_, g)| g.as_str())
        .expect("every model is in all_infos")
}

/// The FMI 3.0 `instantiationToken` the runtime accepts for a model (export's
/// [`instantiation_token`], computed once per process).
pub fn token_of(info: &ModelInfo) -> &'static str {
    static TOKENS: OnceLock<Vec<(&'static str, String)>> = OnceLock::new();
    TOKENS
        .get_or_init(|| {
            all_infos()
                .into_iter()
                .map(|i| (i.identifier, instantiation_token(i)))
                .collect()
        })
        .iter()
        .find(|(id, _)| *id == info.identifier)
        .map(|(_, g)| g.as_str())
        .expect("every model is in all_infos")
}

/// The file stem of the shared library that contains this code.
pub fn library_stem() -> Option<&'static str> {
    static STEM: OnceLock<Option<String>> = OnceLock::new();
    STEM.get_or_init(|| {
        let path = super::platform::own_library_path()?;
        Some(super::platform::library_file_stem(&path).to_string())
    })
    .as_deref()
}

/// The model identifier of this library, if its file is named after one of the models.
pub fn library_model() -> Option<&'static str> {
    let stem = library_stem()?;
    all_infos()
        .into_iter()
        .map(|i| i.identifier)
        .find(|id| *id == stem)
}

/// Create the instance of `interface` of the model whose GUID is `guid` (restricted to this library's model
/// when it is named after one). `Err` carries the logger back with the reason.
pub fn create(
    guid: &str,
    interface: Interface,
    logger: Logger,
) -> Result<Box<dyn Slave>, (Logger, String)> {
    create_for(guid, interface, Standard::Fmi2, (false, false), logger)
}

/// [`create`] for the C functions of `standard`: `key` is the GUID (FMI 2.0) or the
/// instantiation token (FMI 3.0); `cs_events` (eventModeUsed, earlyReturnAllowed) as
/// [`Instance::new_for`].
pub fn create_for(
    guid: &str,
    interface: Interface,
    standard: Standard,
    cs_events: (bool, bool),
    logger: Logger,
) -> Result<Box<dyn Slave>, (Logger, String)> {
    struct Find<'a> {
        standard: Standard,
        cs_events: (bool, bool),
        only: Option<&'static str>,
        guid: &'a str,
        interface: Interface,
        logger: Option<Logger>,
        found: Option<Box<dyn Slave>>,
    }
    impl ModelVisitor for Find<'_> {
        fn visit<M: Model>(&mut self) {
            let info = M::info();
            if self.found.is_some()
                || self.only.is_some_and(|id| id != info.identifier)
                || key_of(self.standard, info) != self.guid
            {
                return;
            }
            if let Some(logger) = self.logger.take() {
                self.found = Some(Box::new(Instance::<M>::new_for(
                    logger,
                    self.interface,
                    self.standard,
                    self.cs_events,
                )));
            }
        }
    }
    let only = library_model();
    let mut f = Find {
        standard,
        cs_events,
        only,
        guid,
        interface,
        logger: Some(logger),
        found: None,
    };
    visit_all(&mut f);
    match f.found {
        Some(s) => Ok(s),
        None => {
            let logger = f
                .logger
                .take()
                .expect("the logger is only taken on success");
            let (function, what) = match standard {
                Standard::Fmi2 => ("fmi2Instantiate", "GUID"),
                Standard::Fmi3 => ("fmi3Instantiate", "instantiation token"),
            };
            let why = match only {
                Some(id) => {
                    let expected = all_infos()
                        .into_iter()
                        .find(|i| i.identifier == id)
                        .map(|i| key_of(standard, i))
                        .unwrap_or_default();
                    format!("{function}: the {what} {guid} does not match {id}'s {what} {expected}; the FMU and its modelDescription.xml do not belong together.")
                }
                None => format!(
                    "{function}: the {what} {guid} belongs to none of the models of this library."
                ),
            };
            Err((logger, why))
        }
    }
}

fn key_of(standard: Standard, info: &ModelInfo) -> &'static str {
    match standard {
        Standard::Fmi2 => guid_of(info),
        Standard::Fmi3 => token_of(info),
    }
}
