//! Sweeps: list-valued planner parameters and `[[families]]` of generated maps, expanded into
//! the experiment's planners and scenarios, each remembering the swept values it stands for.
//!
//! Design choice: a sweep is expanded when the experiment loads, into ordinary planner and
//! scenario entries (labels such as `rrt step=0.5`, scenario names such as
//! `forest-density0.1-3`); the trials never know they belong to a sweep. What the report needs
//! to draw a sweep, the base name and the swept values, rides along as [`Sweep`] in `meta.json`.
//! Lists combine as a cross product, keys in alphabetical order; maps of one family share
//! their seeds across the swept values (map `m` of every density starts from the same seed), so
//! a sweep compares like with like.

use families::Family;
use planner_core::seed::trial_seed;
use results::Sweep;

/// One combination of a cross product: each swept key with one of its values.
pub type Combination = Vec<(String, toml::Value)>;

/// The cross product of the list-valued entries of `table` (keys in `order`); one empty
/// combination when none is a list. An empty list is an error naming its key.
pub fn combinations(table: &toml::Table, order: &[String]) -> Result<Vec<Combination>, String> {
    let mut product: Vec<Combination> = vec![Vec::new()];
    for key in order {
        let Some(toml::Value::Array(values)) = table.get(key) else {
            continue;
        };
        if values.is_empty() {
            return Err(format!("{key}: an empty list sweeps nothing"));
        }
        product = product
            .into_iter()
            .flat_map(|done| {
                values.iter().map(move |v| {
                    let mut next = done.clone();
                    next.push((key.clone(), v.clone()));
                    next
                })
            })
            .collect()
    }
    Ok(product)
}

/// `table` with each swept key set to its value in `combination`.
pub fn with_values(table: &toml::Table, combination: &Combination) -> toml::Table {
    let mut out = table.clone();
    for (key, value) in combination {
        out.insert(key.clone(), value.clone());
    }
    out
}

/// A value as a label writes it: `0.5`, `2`, `true`, `"text"` without quotes.
pub fn show(value: &toml::Value) -> String {
    match value {
        toml::Value::String(s) => s.clone(),
        toml::Value::Float(x) => format!("{x}"),
        other => other.to_string(),
    }
}

/// `base key=value key=value`, the label of a planner variant.
pub fn variant_label(base: &str, combination: &Combination) -> String {
    let mut label = base.to_string();
    for (key, value) in combination {
        label.push_str(&format!(" {key}={}", show(value)));
    }
    label
}

/// The sweep a combination stands for, when it sweeps anything: numbers only (a swept boolean
/// or string is still a variant, but has no axis to draw on).
pub fn sweep_of(base: &str, combination: &Combination) -> Option<Sweep> {
    let values: Vec<(String, f64)> = combination
        .iter()
        .filter_map(|(k, v)| match v {
            toml::Value::Integer(i) => Some((k.clone(), *i as f64)),
            toml::Value::Float(x) => Some((k.clone(), *x)),
            _ => None,
        })
        .collect();
    (!combination.is_empty()).then(|| Sweep {
        base: base.to_string(),
        values,
    })
}

/// One map a `[[families]]` table asks for.
#[derive(Clone, Debug)]
pub struct FamilyMap {
    /// Its scenario name: `label-keyvalue-...-m`, such as `forest-density0.1-3`.
    pub name: String,
    /// The family's options for it, checked.
    pub options: families::Options,
    /// The seed it is generated from.
    pub seed: u64,
    /// The swept values it stands for, if any key is swept.
    pub sweep: Option<Sweep>,
}

/// The maps of a family table: every combination of its list-valued options times `maps` map
/// indices. `index` (the table's place among the experiment's families) and the experiment's
/// `seed` give map `m` its seed, the same for every combination.
pub fn family_maps(
    family: &Family,
    label: &str,
    options: &toml::Table,
    order: &[String],
    maps: u64,
    seed: u64,
    index: u64,
) -> Result<Vec<FamilyMap>, (String, String)> {
    for key in order {
        family
            .param(key)
            .map_err(|e| (key.clone(), e.to_string()))?;
        let numbers = match &options[key] {
            toml::Value::Array(items) => items.iter().all(is_number),
            single => is_number(single),
        };
        if !numbers {
            let message = "must be a number or a list of numbers".to_string();
            return Err((key.clone(), message));
        }
    }
    let product = combinations(options, order).map_err(|e| (String::new(), e))?;
    let family_seed = trial_seed(seed, index);
    let mut found = Vec::new();
    for combination in &product {
        let table = with_values(options, combination);
        let given: Vec<(String, f64)> = order
            .iter()
            .map(|k| (k.clone(), number(&table[k])))
            .collect();
        let checked = family
            .options(&given)
            .map_err(|e| (String::new(), e.to_string()))?;
        let mut stem = label.to_string();
        for (key, value) in combination {
            stem.push_str(&format!("-{key}{}", show(value)));
        }
        for m in 0..maps {
            found.push(FamilyMap {
                name: format!("{stem}-{m}"),
                options: checked.clone(),
                seed: trial_seed(family_seed, m),
                sweep: sweep_of(label, combination),
            });
        }
    }
    Ok(found)
}

fn is_number(v: &toml::Value) -> bool {
    matches!(v, toml::Value::Integer(_) | toml::Value::Float(_))
}

fn number(v: &toml::Value) -> f64 {
    match v {
        toml::Value::Integer(i) => *i as f64,
        toml::Value::Float(x) => *x,
        _ => f64::NAN,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(text: &str) -> (toml::Table, Vec<String>) {
        let t: toml::Table = toml::from_str(text).unwrap();
        let order = t.keys().cloned().collect();
        (t, order)
    }

    #[test]
    fn lists_combine_as_a_cross_product_in_key_order() {
        let (t, order) = table("a = [1, 2]\nb = 0.5\nc = [true, false]");
        let product = combinations(&t, &order).unwrap();
        let labels: Vec<String> = product.iter().map(|c| variant_label("p", c)).collect();
        assert_eq!(
            labels,
            [
                "p a=1 c=true",
                "p a=1 c=false",
                "p a=2 c=true",
                "p a=2 c=false"
            ]
        );
        let sweep = sweep_of("p", &product[3]).unwrap();
        assert_eq!(sweep.values, vec![("a".to_string(), 2.0)]);
        assert_eq!(
            with_values(&t, &product[1])["c"],
            toml::Value::Boolean(false)
        );
    }

    #[test]
    fn no_list_is_one_plain_entry_and_an_empty_list_is_an_error() {
        let (t, order) = table("a = 1");
        assert_eq!(combinations(&t, &order).unwrap(), vec![Vec::new()]);
        assert!(sweep_of("p", &Vec::new()).is_none());
        let (t, order) = table("a = []");
        assert!(
            combinations(&t, &order)
                .unwrap_err()
                .contains("a: an empty list")
        );
    }

    #[test]
    fn family_maps_share_seeds_across_swept_values() {
        let forest = families::find("forest").unwrap();
        let (t, order) = table("density = [0.1, 0.2]\ngap = 0.3");
        let maps = family_maps(forest, "forest", &t, &order, 2, 7, 0).unwrap();
        let names: Vec<&str> = maps.iter().map(|m| m.name.as_str()).collect();
        assert_eq!(
            names,
            [
                "forest-density0.1-0",
                "forest-density0.1-1",
                "forest-density0.2-0",
                "forest-density0.2-1"
            ]
        );
        assert_eq!(maps[0].seed, maps[2].seed);
        assert_ne!(maps[0].seed, maps[1].seed);
        let options = &maps[3].options;
        assert_eq!((options.get("density"), options.get("gap")), (0.2, 0.3));
        let (bad, order) = table("density = [0.1, \"x\"]");
        let (key, message) = family_maps(forest, "f", &bad, &order, 1, 7, 0).unwrap_err();
        assert_eq!(key, "density");
        assert!(message.contains("list of numbers"));
        let (bad, order) = table("density = 0.9");
        let (_, message) = family_maps(forest, "f", &bad, &order, 1, 7, 0).unwrap_err();
        assert!(message.contains("[0, 0.5]"), "{message}");
    }
}
