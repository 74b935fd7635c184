//! [`Inflation`]: Nav2-style exponential inflation around obstacles.

use super::{Boundary, CellRect, Codes, DistanceField, FieldLayer, LayerError, check_param};
use crate::{Cell, GridMap};
use adfa_search_core::{Cost, NodeCost};

/// Parameters of the [`Inflation`] layer. Distances in cells, the cost in the layer's units.
#[derive(Copy, Clone, PartialEq, Debug)]
pub struct InflationParams {
    /// Cells closer than this to an obstacle are impassable (the inscribed radius).
    pub inscribed: f64,
    /// Cells at or beyond this distance cost nothing extra (Nav2's `inflation_radius`).
    pub radius: f64,
    /// Exponential rate per cell (Nav2's `cost_scaling_factor` times the resolution).
    pub scaling: f64,
    /// Entry cost at the inscribed radius.
    pub max_cost: f64,
    /// What the outside of the map counts as.
    pub boundary: Boundary,
}

impl InflationParams {
    /// Inflation from `inscribed` to `radius` cells with peak cost `max_cost`, and a rate that
    /// brings the cost down to `e⁻² ≈ 13.5 %` of the peak at the outer radius.
    pub fn new(inscribed: f64, radius: f64, max_cost: f64) -> Self {
        let span = radius - inscribed;
        InflationParams {
            inscribed,
            radius,
            scaling: if span > 0.0 { 2.0 / span } else { 0.0 },
            max_cost,
            boundary: Boundary::Obstacle,
        }
    }

    /// The entry cost at distance `d` (cells): `None` inside the inscribed radius,
    /// `max_cost · exp(−scaling · (d − inscribed))` up to `radius`, 0 beyond (before the
    /// layer's quantisation to 254 levels).
    pub fn cost_at(&self, d: f64) -> Option<f64> {
        if d < self.inscribed {
            None
        } else if d >= self.radius {
            Some(0.0)
        } else {
            Some(self.max_cost * (-self.scaling * (d - self.inscribed)).exp())
        }
    }
}

const LEVELS: f64 = 254.0;
const BLOCKED: u8 = 255;

/// Nav2-style inflation: impassable inside the inscribed radius, then an entry cost falling
/// exponentially with the distance to the nearest obstacle, zero from the inflation radius on.
///
/// Like Nav2's costmap, costs are quantised to 254 levels of `max_cost` (one byte per cell).
///
/// ```
/// use adfa_grid_maps::GridMap;
/// use adfa_grid_maps::layers::{Inflation, InflationParams};
/// use adfa_search_core::NodeCost;
/// let mut grid = GridMap::new(12, 3).unwrap();
/// grid.set_free(0, 1, false).unwrap();
/// let mut p = InflationParams::new(1.0, 6.0, 1.5);
/// p.boundary = adfa_grid_maps::layers::Boundary::Free;
/// let inf = Inflation::<f64>::new(&grid, p).unwrap();
/// let cost = |x| inf.entry_cost(grid.cell(x, 1).unwrap());
/// assert_eq!(cost(1), None); // 0.5 from the obstacle: inside the inscribed radius
/// assert!(cost(2).unwrap() > cost(3).unwrap());
/// assert_eq!(cost(8), Some(0.0));
/// ```
#[derive(Clone, Debug)]
pub struct Inflation<C> {
    params: InflationParams,
    field: DistanceField,
    codes: Codes<C>,
}

impl<C: Cost> Inflation<C> {
    /// Builds the layer for `grid`.
    ///
    /// Memory: 5 bytes per padded cell (distance field and cost code).
    ///
    /// # Errors
    /// [`LayerError::InvalidParameter`] for NaN, negative or infinite parameters or a radius
    /// below the inscribed radius; [`LayerError::UnrepresentableCost`] when the peak cost does
    /// not fit `C`.
    pub fn new(grid: &GridMap, params: InflationParams) -> Result<Self, LayerError> {
        check_param("inscribed radius", params.inscribed)?;
        check_param("inflation radius", params.radius)?;
        check_param("cost scaling", params.scaling)?;
        check_param("max cost", params.max_cost)?;
        if params.radius < params.inscribed {
            return Err(LayerError::InvalidParameter {
                name: "inflation radius (below the inscribed radius)",
                value: params.radius,
            });
        }
        let mut table: Box<[Option<C>; 256]> = Box::new([None; 256]);
        for code in 0..=254u8 {
            let v = params.max_cost * f64::from(code) / LEVELS;
            table[code as usize] = Some(C::from_f64(v).ok_or(LayerError::UnrepresentableCost {
                name: "max cost",
                value: params.max_cost,
            })?);
        }
        let field = DistanceField::capped(grid, params.boundary, params.radius)?;
        let mut layer = Inflation {
            params,
            field,
            codes: Codes {
                codes: vec![BLOCKED; grid.padded_len()],
                table,
            },
        };
        let full = CellRect::new(0, 0, grid.width() - 1, grid.height() - 1);
        layer.recompute(grid, full, &mut Vec::new());
        Ok(layer)
    }

    fn code_at(&self, grid: &GridMap, c: Cell) -> u8 {
        if !grid.is_free(c) {
            return BLOCKED;
        }
        let d = f64::from(self.field.distance(c));
        match self.params.cost_at(d) {
            None => BLOCKED,
            Some(v) if self.params.max_cost > 0.0 => (v / self.params.max_cost * LEVELS)
                .round()
                .clamp(0.0, LEVELS) as u8,
            Some(_) => 0,
        }
    }

    fn recompute(&mut self, grid: &GridMap, r: CellRect, changed: &mut Vec<Cell>) {
        for c in r.cells(grid) {
            let code = self.code_at(grid, c);
            let old = &mut self.codes.codes[c.index()];
            if *old != code {
                if self.codes.table[*old as usize] != self.codes.table[code as usize] {
                    changed.push(c);
                }
                *old = code;
            }
        }
    }

    /// The parameters.
    pub fn params(&self) -> &InflationParams {
        &self.params
    }

    /// The distance field (capped at the inflation radius).
    pub fn field(&self) -> &DistanceField {
        &self.field
    }

    /// The quantised level of a cell: 0 free, 1..=254 inflated, 255 impassable.
    pub fn level(&self, cell: Cell) -> u8 {
        self.codes.codes[cell.index()]
    }

    /// A copy of `grid` with the impassable cells blocked.
    pub fn dilated_map(&self, grid: &GridMap) -> GridMap {
        let mut out = grid.clone();
        for c in grid.cells() {
            if self.codes.codes[c.index()] == BLOCKED {
                out.set(c, false);
            }
        }
        out
    }
}

impl<C: Cost> NodeCost<Cell, C> for Inflation<C> {
    #[inline(always)]
    fn entry_cost(&self, node: Cell) -> Option<C> {
        self.codes.cost(node)
    }
}

impl<C: Cost> NodeCost<Cell, C> for &Inflation<C> {
    #[inline(always)]
    fn entry_cost(&self, node: Cell) -> Option<C> {
        self.codes.cost(node)
    }
}

impl<C: Cost> FieldLayer for Inflation<C> {
    fn field(&self) -> &DistanceField {
        &self.field
    }

    fn field_mut(&mut self) -> &mut DistanceField {
        &mut self.field
    }

    fn recompute_region(&mut self, grid: &GridMap, region: CellRect, changed: &mut Vec<Cell>) {
        self.recompute(grid, region, changed);
    }
}
