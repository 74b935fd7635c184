//! JSON graph files (`adfa plan --graph FILE.json`): loading, validation, and search by node id.
//!
//! Format:
//!
//! ```json
//! {"directed": false,
//!  "nodes": [{"id": 0, "x": 0.0, "y": 1.5}, {"id": 7, "x": 2.0, "y": 1.5}],
//!  "edges": [{"from": 0, "to": 7, "cost": 2.0}]}
//! ```
//!
//! - `directed` is optional (default `false`: every edge can be used both ways).
//! - Node ids are non-negative integers, unique, in any order; `x` and `y` are optional
//!   but must come together.
//! - `cost` is optional: the Euclidean length between the two nodes' positions (both must
//!   have them). Costs must be finite and non-negative.
//!
//! Anything malformed (bad JSON, duplicate ids, edges to unknown ids, negative, NaN or infinite
//! costs, missing positions for a default cost) is a [`GraphFileError`], never a panic.
//!
//! The graph is stored as a compressed adjacency array with dense [`GraphNode`] indices, so
//! the engine searches it without hashing. The heuristic is the straight-line distance
//! scaled by the largest factor that keeps it admissible and consistent for the given costs
//! (`min cost / length` over the edges), or zero when positions are missing.
//!
//! ```
//! use adfa_cli::graph_file::{GraphQuery, JsonGraph};
//! let g = JsonGraph::from_json_str(r#"{
//!     "nodes": [{"id": 10, "x": 0, "y": 0}, {"id": 20, "x": 3, "y": 4}, {"id": 30, "x": 6, "y": 0}],
//!     "edges": [{"from": 10, "to": 20}, {"from": 20, "to": 30}, {"from": 10, "to": 30, "cost": 11.0}]
//! }"#).unwrap();
//! let plan = g.plan(10, 30, &GraphQuery::astar()).unwrap();
//! assert_eq!(plan.path, vec![10, 20, 30]);
//! assert_eq!(plan.cost, Some(10.0));
//! ```

use adfa_grid_maps::Limits;
use adfa_search_core::{
    Budget, DenseSpace, Engine, Heuristic, Predecessors, SearchError, SearchParams, SearchSpace,
    SearchStats, SearchStatus, Target,
};
use serde::Deserialize;
use serde::de::{self, DeserializeSeed, MapAccess, SeqAccess, Visitor};
use std::cell::Cell;
use std::collections::HashMap;
use std::fmt;
use std::path::Path;
use thiserror::Error;

/// How many grid cells of [`Limits::max_cells`] one node or edge of a graph counts as: a
/// loaded node takes about 100 bytes (id, index, position, adjacency offsets, engine state,
/// the parsed record), an edge about 80, against 32 bytes budgeted per grid cell.
pub const CELLS_PER_GRAPH_ITEM: u64 = 4;

/// Largest coordinate magnitude, total of all edge costs and heuristic value accepted: far
/// beyond any real graph, small enough that `g + ε·h` never overflows to infinity (which
/// would make reachable nodes look unreachable).
pub const MAX_MAGNITUDE: f64 = 1e290;

/// Bytes of JSON text accepted per allowed node or edge (with generous room for whitespace).
const JSON_BYTES_PER_ITEM: u64 = 256;

/// What can go wrong loading a graph file or searching it by ids.
#[derive(Debug, Error)]
pub enum GraphFileError {
    /// The file could not be read.
    #[error("cannot read graph file {path}: {source}")]
    Io {
        /// The path given (control characters escaped).
        path: String,
        /// The underlying error.
        source: std::io::Error,
    },
    /// The path is not a regular file (a folder, FIFO, device): refused unopened.
    #[error("cannot read graph file {path}: not a regular file ({what})")]
    NotRegularFile {
        /// The path given (control characters escaped).
        path: String,
        /// What it is, e.g. `"a FIFO"`.
        what: &'static str,
    },
    /// Not JSON, or not the expected shape (serde's message carries line and column).
    #[error("malformed graph JSON: {0}")]
    Json(String),
    /// Two nodes share an id.
    #[error("duplicate node id {0}")]
    DuplicateId(u64),
    /// A node with `x` but no `y` (or the reverse), or a non-finite coordinate.
    #[error("node {id} has invalid coordinates: {reason}")]
    InvalidCoordinates {
        /// The node id.
        id: u64,
        /// What is wrong.
        reason: &'static str,
    },
    /// An edge refers to a node id that is not in `nodes`.
    #[error("edge #{edge} refers to unknown node id {id}")]
    UnknownNode {
        /// Position of the edge in `edges` (from 0).
        edge: usize,
        /// The unknown id.
        id: u64,
    },
    /// An edge cost that is negative, NaN or infinite.
    #[error("edge #{edge} ({from} -> {to}) has invalid cost {cost}: costs must be finite and >= 0")]
    InvalidCost {
        /// Position of the edge in `edges`.
        edge: usize,
        /// Tail id.
        from: u64,
        /// Head id.
        to: u64,
        /// The cost given.
        cost: f64,
    },
    /// An edge without `cost` whose ends do not both have positions.
    #[error("edge #{edge} ({from} -> {to}) has no cost and its nodes lack x/y for a Euclidean one")]
    MissingCost {
        /// Position of the edge in `edges`.
        edge: usize,
        /// Tail id.
        from: u64,
        /// Head id.
        to: u64,
    },
    /// Edge costs whose sum exceeds [`MAX_MAGNITUDE`]: path costs could overflow.
    #[error("edge costs are too large: they sum to more than {MAX_MAGNITUDE:e}")]
    CostOverflow,
    /// More nodes or edges than 32-bit indices address.
    #[error("graph too large: at most 2^32 - 2 nodes and edges")]
    TooLarge,
    /// More nodes plus edges than the size limit allows (refused while parsing, before the
    /// lists are built), or a file too long to hold a graph within it.
    #[error(
        "graph too large: more than {max_items} nodes and edges, the most the size limit allows"
    )]
    OverLimit {
        /// The largest number of nodes plus edges accepted.
        max_items: u64,
    },
    /// A start or goal id that is not a node.
    #[error("{role} node id {id} is not in the graph")]
    UnknownQueryNode {
        /// `"start"` or `"goal"`.
        role: &'static str,
        /// The id asked for.
        id: u64,
    },
    /// The search rejected its input (e.g. an invalid weight).
    #[error(transparent)]
    Search(#[from] SearchError),
}

/// The parsed file. Deserialised through [`GraphSeed`], which counts nodes and edges as they
/// arrive and stops at the limit.
struct RawGraph {
    directed: bool,
    nodes: Vec<RawNode>,
    edges: Vec<RawEdge>,
}

/// Deserialises a [`RawGraph`] (the shape `{"directed"?, "nodes", "edges"?}`, no other keys)
/// with at most `max_items` nodes plus edges; `tripped` records that the limit stopped it.
struct GraphSeed<'a> {
    max_items: u64,
    tripped: &'a Cell<bool>,
}

/// A list that counts its elements against the shared budget.
struct LimitedList<'a, T> {
    left: &'a Cell<u64>,
    tripped: &'a Cell<bool>,
    _element: std::marker::PhantomData<T>,
}

impl<'de, T: Deserialize<'de>> DeserializeSeed<'de> for LimitedList<'_, T> {
    type Value = Vec<T>;
    fn deserialize<D: de::Deserializer<'de>>(self, d: D) -> Result<Vec<T>, D::Error> {
        d.deserialize_seq(self)
    }
}

impl<'de, T: Deserialize<'de>> Visitor<'de> for LimitedList<'_, T> {
    type Value = Vec<T>;
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a list")
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Vec<T>, A::Error> {
        let mut out = Vec::new();
        loop {
            if self.left.get() == 0 {
                // One more element would be over the limit: stop if there is one.
                if seq.next_element::<de::IgnoredAny>()?.is_some() {
                    self.tripped.set(true);
                    return Err(de::Error::custom("over the size limit"));
                }
                return Ok(out);
            }
            match seq.next_element()? {
                Some(v) => {
                    out.push(v);
                    self.left.set(self.left.get() - 1);
                }
                None => return Ok(out),
            }
        }
    }
}

impl<'de> DeserializeSeed<'de> for GraphSeed<'_> {
    type Value = RawGraph;
    fn deserialize<D: de::Deserializer<'de>>(self, d: D) -> Result<RawGraph, D::Error> {
        d.deserialize_map(self)
    }
}

impl<'de> Visitor<'de> for GraphSeed<'_> {
    type Value = RawGraph;
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a graph object with `nodes` and optional `edges` and `directed`")
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<RawGraph, A::Error> {
        const FIELDS: &[&str] = &["directed", "nodes", "edges"];
        let left = Cell::new(self.max_items);
        let (mut directed, mut nodes, mut edges) = (None, None, None);
        while let Some(key) = map.next_key::<String>()? {
            match key.as_str() {
                "directed" if directed.is_none() => directed = Some(map.next_value()?),
                "nodes" if nodes.is_none() => {
                    nodes = Some(map.next_value_seed(LimitedList {
                        left: &left,
                        tripped: self.tripped,
                        _element: std::marker::PhantomData,
                    })?);
                }
                "edges" if edges.is_none() => {
                    edges = Some(map.next_value_seed(LimitedList {
                        left: &left,
                        tripped: self.tripped,
                        _element: std::marker::PhantomData,
                    })?);
                }
                "directed" | "nodes" | "edges" => {
                    return Err(de::Error::custom(format_args!("duplicate field `{key}`")));
                }
                other => return Err(de::Error::unknown_field(other, FIELDS)),
            }
        }
        Ok(RawGraph {
            directed: directed.unwrap_or(false),
            nodes: nodes.ok_or_else(|| de::Error::missing_field("nodes"))?,
            edges: edges.unwrap_or_default(),
        })
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawNode {
    id: u64,
    x: Option<f64>,
    y: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawEdge {
    from: u64,
    to: u64,
    cost: Option<f64>,
}

/// A node of a [`JsonGraph`]: its dense index (not its file id; see [`JsonGraph::id`]).
#[derive(Copy, Clone, PartialEq, Eq, PartialOrd, Ord, Hash, Debug)]
pub struct GraphNode(pub u32);

/// A validated graph from a JSON file, searchable as a dense space.
#[derive(Clone, Debug)]
pub struct JsonGraph {
    directed: bool,
    ids: Vec<u64>,
    index: HashMap<u64, u32>,
    positions: Option<Vec<[f64; 2]>>,
    /// Forward adjacency: edges of node `i` are `out[out_start[i]..out_start[i + 1]]`.
    out_start: Vec<u32>,
    out: Vec<(u32, f64)>,
    /// Reverse adjacency (directed graphs only; undirected ones reuse `out`).
    in_start: Vec<u32>,
    inc: Vec<(u32, f64)>,
    edges_in_file: usize,
    heuristic_scale: f64,
}

/// Options of [`JsonGraph::plan`].
#[derive(Clone, Debug)]
pub struct GraphQuery {
    /// Heuristic weight ε ≥ 1 (1 = A*).
    pub weight: f64,
    /// Use the scaled Euclidean heuristic (false: Dijkstra / uniform-cost search).
    pub use_heuristic: bool,
    /// Limits.
    pub budget: Budget,
}

impl GraphQuery {
    /// A* with the scaled Euclidean heuristic.
    pub fn astar() -> Self {
        GraphQuery {
            weight: 1.0,
            use_heuristic: true,
            budget: Budget::unlimited(),
        }
    }

    /// Dijkstra's algorithm (no heuristic).
    pub fn dijkstra() -> Self {
        GraphQuery {
            use_heuristic: false,
            ..GraphQuery::astar()
        }
    }

    /// Weighted A* with weight `weight` (checked when planning).
    pub fn weighted(weight: f64) -> Self {
        GraphQuery {
            weight,
            ..GraphQuery::astar()
        }
    }
}

/// The result of [`JsonGraph::plan`], in file ids.
#[derive(Clone, Debug, PartialEq)]
pub struct GraphPlan {
    /// How the search ended.
    pub status: SearchStatus,
    /// Node ids from start to goal (empty when no path; towards the best node so far when
    /// the budget ran out).
    pub path: Vec<u64>,
    /// Cost of `path` (`None` when there is none).
    pub cost: Option<f64>,
    /// Suboptimality bound of a found path (`cost ≤ bound × optimal`).
    pub bound: f64,
    /// Expansions, generated nodes, time.
    pub stats: SearchStats,
}

/// Reads and validates a graph file within [`Limits::default`].
///
/// # Errors
/// [`GraphFileError::Io`] and every validation error of [`JsonGraph::from_json_str`].
pub fn load(path: impl AsRef<Path>) -> Result<JsonGraph, GraphFileError> {
    load_with(path, &Limits::default())
}

/// Reads and validates a graph file of at most `limits.max_cells / CELLS_PER_GRAPH_ITEM`
/// nodes plus edges (see [`JsonGraph::from_json_str_with`]); a file longer than 256 bytes per
/// allowed item is refused unread.
///
/// # Errors
/// As [`load`], plus [`GraphFileError::OverLimit`].
pub fn load_with(path: impl AsRef<Path>, limits: &Limits) -> Result<JsonGraph, GraphFileError> {
    use adfa_grid_maps::files::{FileError, read_capped};
    let path = path.as_ref();
    let shown = || adfa_grid_maps::quote::path(path);
    let max_items = max_items(limits);
    let max_bytes = max_items
        .saturating_mul(JSON_BYTES_PER_ITEM)
        .saturating_add(1 << 20);
    let bytes = read_capped(path, max_bytes).map_err(|e| match e {
        FileError::TooLarge { .. } => GraphFileError::OverLimit { max_items },
        FileError::NotRegular { what } => GraphFileError::NotRegularFile {
            path: shown(),
            what,
        },
        FileError::Io(source) => GraphFileError::Io {
            path: shown(),
            source,
        },
    })?;
    let text = String::from_utf8(bytes).map_err(|_| GraphFileError::Io {
        path: shown(),
        source: std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            "stream did not contain valid UTF-8",
        ),
    })?;
    JsonGraph::from_json_str_with(&text, limits)
}

fn max_items(limits: &Limits) -> u64 {
    limits.max_cells / CELLS_PER_GRAPH_ITEM
}

impl JsonGraph {
    /// Parses and validates a graph from JSON text, within [`Limits::default`].
    ///
    /// # Errors
    /// See [`GraphFileError`].
    pub fn from_json_str(text: &str) -> Result<Self, GraphFileError> {
        Self::from_json_str_with(text, &Limits::default())
    }

    /// As [`JsonGraph::from_json_str`], refusing graphs of more than
    /// `limits.max_cells / CELLS_PER_GRAPH_ITEM` nodes plus edges while parsing
    /// ([`GraphFileError::OverLimit`]), before the adjacency arrays are built.
    ///
    /// Memory: about 100 bytes per node and 80 per edge while loading, then 36 per node
    /// (plus 16 per node of engine state when searched) and 16 per edge direction.
    ///
    /// ```
    /// use adfa_cli::graph_file::{GraphFileError, JsonGraph};
    /// use adfa::grid::Limits;
    /// let text = r#"{"nodes": [{"id": 0}, {"id": 1}], "edges": [{"from": 0, "to": 1, "cost": 1}]}"#;
    /// assert!(JsonGraph::from_json_str_with(text, &Limits::new(12)).is_ok()); // 3 items × 4
    /// let err = JsonGraph::from_json_str_with(text, &Limits::new(11)).unwrap_err();
    /// assert!(matches!(err, GraphFileError::OverLimit { max_items: 2 }));
    /// ```
    ///
    /// # Errors
    /// See [`GraphFileError`].
    pub fn from_json_str_with(text: &str, limits: &Limits) -> Result<Self, GraphFileError> {
        let max_items = max_items(limits);
        let tripped = Cell::new(false);
        let mut de = serde_json::Deserializer::from_str(text);
        let raw = GraphSeed {
            max_items,
            tripped: &tripped,
        }
        .deserialize(&mut de)
        .and_then(|raw| de.end().map(|()| raw));
        match raw {
            Ok(raw) => Self::from_raw(raw),
            Err(_) if tripped.get() => Err(GraphFileError::OverLimit { max_items }),
            Err(e) => Err(GraphFileError::Json(
                adfa_grid_maps::quote::escaped(&e.to_string()).into_owned(),
            )),
        }
    }

    fn from_raw(raw: RawGraph) -> Result<Self, GraphFileError> {
        let n = raw.nodes.len();
        if n >= u32::MAX as usize - 1 || raw.edges.len() >= (u32::MAX as usize - 1) / 2 {
            return Err(GraphFileError::TooLarge);
        }
        let mut ids = Vec::with_capacity(n);
        let mut index = HashMap::with_capacity(n);
        let mut positions = Vec::with_capacity(n);
        let mut all_positioned = true;
        for (i, node) in raw.nodes.iter().enumerate() {
            if index.insert(node.id, i as u32).is_some() {
                return Err(GraphFileError::DuplicateId(node.id));
            }
            ids.push(node.id);
            match (node.x, node.y) {
                (Some(x), Some(y)) => {
                    if !(x.is_finite() && y.is_finite()) {
                        return Err(GraphFileError::InvalidCoordinates {
                            id: node.id,
                            reason: "x and y must be finite numbers",
                        });
                    }
                    if x.abs().max(y.abs()) > MAX_MAGNITUDE {
                        return Err(GraphFileError::InvalidCoordinates {
                            id: node.id,
                            reason: "x and y must be at most 1e290 in magnitude",
                        });
                    }
                    positions.push(Some([x, y]));
                }
                (None, None) => {
                    all_positioned = false;
                    positions.push(None);
                }
                _ => {
                    return Err(GraphFileError::InvalidCoordinates {
                        id: node.id,
                        reason: "x and y must be given together",
                    });
                }
            }
        }
        let mut edges: Vec<(u32, u32, f64)> = Vec::with_capacity(raw.edges.len());
        let mut scale = f64::INFINITY;
        let mut total = 0.0f64;
        for (k, e) in raw.edges.iter().enumerate() {
            let lookup = |id: u64| {
                index
                    .get(&id)
                    .copied()
                    .ok_or(GraphFileError::UnknownNode { edge: k, id })
            };
            let (a, b) = (lookup(e.from)?, lookup(e.to)?);
            let length = match (positions[a as usize], positions[b as usize]) {
                (Some(p), Some(q)) => Some((p[0] - q[0]).hypot(p[1] - q[1])),
                _ => None,
            };
            let cost = match (e.cost, length) {
                (Some(c), _) => c,
                (None, Some(l)) => l,
                (None, None) => {
                    return Err(GraphFileError::MissingCost {
                        edge: k,
                        from: e.from,
                        to: e.to,
                    });
                }
            };
            if !(cost.is_finite() && cost >= 0.0) {
                return Err(GraphFileError::InvalidCost {
                    edge: k,
                    from: e.from,
                    to: e.to,
                    cost,
                });
            }
            total += cost;
            if total > MAX_MAGNITUDE {
                return Err(GraphFileError::CostOverflow);
            }
            if let Some(l) = length.filter(|&l| l > 0.0 && l.is_finite()) {
                scale = scale.min(cost / l);
            }
            edges.push((a, b, cost));
        }

        let heuristic_scale = if all_positioned && n > 0 {
            // No edge with a length: any scale is admissible; keep 1. Shave an ulp-sized
            // margin so rounding cannot make the heuristic inconsistent.
            let mut s = if scale.is_finite() { scale } else { 1.0 };
            // Every straight-line distance is at most the bounding box's diagonal: cap the
            // scale so that no heuristic value exceeds MAX_MAGNITUDE (a smaller scale stays
            // admissible and consistent).
            let diagonal = bounding_diagonal(&positions);
            if diagonal > 0.0 {
                s = s.min(MAX_MAGNITUDE / diagonal);
            }
            s * (1.0 - 1e-12)
        } else {
            0.0
        };
        let (out_start, out) = csr(n, &edges, !raw.directed, false);
        let (in_start, inc) = if raw.directed {
            csr(n, &edges, false, true)
        } else {
            (Vec::new(), Vec::new())
        };
        Ok(JsonGraph {
            directed: raw.directed,
            ids,
            index,
            positions: all_positioned.then(|| positions.into_iter().flatten().collect()),
            out_start,
            out,
            in_start,
            inc,
            edges_in_file: raw.edges.len(),
            heuristic_scale,
        })
    }

    /// Whether edges are one-way.
    pub fn is_directed(&self) -> bool {
        self.directed
    }

    /// Number of nodes.
    pub fn node_count(&self) -> usize {
        self.ids.len()
    }

    /// Number of edges in the file (an undirected edge counts once).
    pub fn edge_count(&self) -> usize {
        self.edges_in_file
    }

    /// The dense node of a file id.
    pub fn node_of(&self, id: u64) -> Option<GraphNode> {
        self.index.get(&id).map(|&i| GraphNode(i))
    }

    /// The file id of a node (`None` for an out-of-range index).
    pub fn id(&self, node: GraphNode) -> Option<u64> {
        self.ids.get(node.0 as usize).copied()
    }

    /// The position of a node, when the file gives every node one.
    pub fn position(&self, node: GraphNode) -> Option<[f64; 2]> {
        self.positions.as_ref()?.get(node.0 as usize).copied()
    }

    /// The factor applied to straight-line distances in the heuristic (0 without positions).
    pub fn heuristic_scale(&self) -> f64 {
        self.heuristic_scale
    }

    /// The admissible, consistent heuristic towards `goal` (see the module docs).
    pub fn heuristic(&self, goal: GraphNode) -> GraphHeuristic<'_> {
        GraphHeuristic {
            positions: self.positions.as_deref().unwrap_or(&[]),
            goal: self.position(goal),
            scale: self.heuristic_scale,
        }
    }

    /// Searches from file id `start` to file id `goal` with a fresh engine.
    ///
    /// # Errors
    /// [`GraphFileError::UnknownQueryNode`]; [`GraphFileError::Search`] for an invalid weight.
    pub fn plan(
        &self,
        start: u64,
        goal: u64,
        query: &GraphQuery,
    ) -> Result<GraphPlan, GraphFileError> {
        self.plan_with(&mut Engine::new(), start, goal, query)
    }

    /// As [`JsonGraph::plan`], reusing `engine` (no allocation once warm).
    ///
    /// # Errors
    /// As [`JsonGraph::plan`].
    pub fn plan_with(
        &self,
        engine: &mut Engine<GraphNode, f64>,
        start: u64,
        goal: u64,
        query: &GraphQuery,
    ) -> Result<GraphPlan, GraphFileError> {
        let s = self
            .node_of(start)
            .ok_or(GraphFileError::UnknownQueryNode {
                role: "start",
                id: start,
            })?;
        let g = self.node_of(goal).ok_or(GraphFileError::UnknownQueryNode {
            role: "goal",
            id: goal,
        })?;
        let params = SearchParams::weighted(query.weight).with_budget(query.budget.clone());
        let mut h = self.heuristic(g);
        if !query.use_heuristic {
            h.scale = 0.0;
        }
        let r = engine.search(self, s, &Target(g), &h, &params)?;
        let (path, cost) = match r.path {
            Some(p) => (
                p.nodes.iter().map(|&n| self.ids[n.0 as usize]).collect(),
                Some(p.cost),
            ),
            None => (Vec::new(), None),
        };
        Ok(GraphPlan {
            status: r.status,
            path,
            cost,
            bound: r.bound,
            stats: r.stats,
        })
    }
}

/// Diagonal of the bounding box of the known positions (0 without any).
fn bounding_diagonal(positions: &[Option<[f64; 2]>]) -> f64 {
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    for p in positions.iter().flatten() {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    if lo[0] > hi[0] {
        return 0.0;
    }
    (hi[0] - lo[0]).hypot(hi[1] - lo[1])
}

/// Compressed adjacency of `edges` (`(from, to, cost)`), both ways when `both`, reversed when
/// `reverse`.
fn csr(
    n: usize,
    edges: &[(u32, u32, f64)],
    both: bool,
    reverse: bool,
) -> (Vec<u32>, Vec<(u32, f64)>) {
    let mut degree = vec![0u32; n + 1];
    let ends = |&(a, b, _): &(u32, u32, f64)| if reverse { (b, a) } else { (a, b) };
    for e in edges {
        let (a, b) = ends(e);
        degree[a as usize + 1] += 1;
        if both {
            degree[b as usize + 1] += 1;
        }
    }
    for i in 0..n {
        degree[i + 1] += degree[i];
    }
    let start = degree.clone();
    let mut fill = degree;
    let mut out = vec![(0u32, 0.0f64); start[n] as usize];
    for e in edges {
        let (a, b) = ends(e);
        out[fill[a as usize] as usize] = (b, e.2);
        fill[a as usize] += 1;
        if both {
            out[fill[b as usize] as usize] = (a, e.2);
            fill[b as usize] += 1;
        }
    }
    (start, out)
}

impl SearchSpace for JsonGraph {
    type Node = GraphNode;
    type Cost = f64;

    #[inline]
    fn successors(&self, node: GraphNode, out: &mut Vec<(GraphNode, f64)>) {
        let i = node.0 as usize;
        if i + 1 >= self.out_start.len() {
            return;
        }
        let (lo, hi) = (self.out_start[i] as usize, self.out_start[i + 1] as usize);
        out.extend(self.out[lo..hi].iter().map(|&(m, c)| (GraphNode(m), c)));
    }

    fn is_valid_node(&self, node: GraphNode) -> bool {
        (node.0 as usize) < self.ids.len()
    }
}

impl DenseSpace for JsonGraph {
    fn node_bound(&self) -> usize {
        self.ids.len()
    }
    #[inline(always)]
    fn index(&self, node: GraphNode) -> usize {
        node.0 as usize
    }
    #[inline(always)]
    fn node(&self, index: usize) -> GraphNode {
        GraphNode(index as u32)
    }
}

impl Predecessors for JsonGraph {
    fn predecessors(&self, node: GraphNode, out: &mut Vec<(GraphNode, f64)>) {
        if !self.directed {
            return self.successors(node, out);
        }
        let i = node.0 as usize;
        if i + 1 >= self.in_start.len() {
            return;
        }
        let (lo, hi) = (self.in_start[i] as usize, self.in_start[i + 1] as usize);
        out.extend(self.inc[lo..hi].iter().map(|&(m, c)| (GraphNode(m), c)));
    }
}

/// The scaled straight-line heuristic of a [`JsonGraph`] (zero without positions).
#[derive(Copy, Clone, Debug)]
pub struct GraphHeuristic<'a> {
    positions: &'a [[f64; 2]],
    goal: Option<[f64; 2]>,
    scale: f64,
}

impl Heuristic<GraphNode, f64> for GraphHeuristic<'_> {
    #[inline]
    fn estimate(&self, node: GraphNode) -> f64 {
        match (self.goal, self.positions.get(node.0 as usize)) {
            (Some(g), Some(p)) if self.scale > 0.0 => self.scale * (p[0] - g[0]).hypot(p[1] - g[1]),
            _ => 0.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use adfa_search_core::{SearchStatus, costs_agree, path_cost};
    use proptest::prelude::*;

    fn err(text: &str) -> GraphFileError {
        JsonGraph::from_json_str(text).unwrap_err()
    }

    #[test]
    fn malformed_graphs_are_clear_errors() {
        assert!(matches!(err("{"), GraphFileError::Json(_)));
        assert!(matches!(err(r#"{"edges": []}"#), GraphFileError::Json(_)));
        assert!(matches!(
            err(r#"{"nodes": [{"id": -1}]}"#),
            GraphFileError::Json(_)
        ));
        assert!(matches!(
            err(r#"{"nodes": [{"id": 0, "z": 1}]}"#),
            GraphFileError::Json(_)
        ));
        assert!(matches!(
            err(r#"{"nodes": [{"id": 3}, {"id": 3}]}"#),
            GraphFileError::DuplicateId(3)
        ));
        assert!(matches!(
            err(r#"{"nodes": [{"id": 0, "x": 1.0}]}"#),
            GraphFileError::InvalidCoordinates { id: 0, .. }
        ));
        assert!(matches!(
            err(r#"{"nodes": [{"id": 0}], "edges": [{"from": 0, "to": 9, "cost": 1}]}"#),
            GraphFileError::UnknownNode { edge: 0, id: 9 }
        ));
        assert!(matches!(
            err(
                r#"{"nodes": [{"id": 0}, {"id": 1}], "edges": [{"from": 0, "to": 1, "cost": -2}]}"#
            ),
            GraphFileError::InvalidCost { edge: 0, .. }
        ));
        // JSON has no NaN; an overflowing literal is rejected one way or the other.
        let e = err(
            r#"{"nodes": [{"id": 0}, {"id": 1}], "edges": [{"from": 0, "to": 1, "cost": 1e999}]}"#,
        );
        assert!(
            matches!(
                e,
                GraphFileError::Json(_) | GraphFileError::InvalidCost { .. }
            ),
            "{e}"
        );
        assert!(matches!(
            err(
                r#"{"nodes": [{"id": 0}, {"id": 1, "x": 0, "y": 0}], "edges": [{"from": 0, "to": 1}]}"#
            ),
            GraphFileError::MissingCost {
                edge: 0,
                from: 0,
                to: 1
            }
        ));
        let g = JsonGraph::from_json_str(r#"{"nodes": [{"id": 0}]}"#).unwrap();
        assert!(matches!(
            g.plan(0, 5, &GraphQuery::astar()),
            Err(GraphFileError::UnknownQueryNode {
                role: "goal",
                id: 5
            })
        ));
        assert!(matches!(
            g.plan(0, 0, &GraphQuery::weighted(0.5)),
            Err(GraphFileError::Search(SearchError::InvalidWeight(_)))
        ));
        let e = load("/nonexistent/graph.json").unwrap_err();
        assert!(matches!(e, GraphFileError::Io { .. }));
        assert!(e.to_string().contains("/nonexistent/graph.json"));
    }

    #[test]
    fn directed_edges_are_one_way_and_predecessors_reverse_them() {
        let text = r#"{"directed": true,
            "nodes": [{"id": 1, "x": 0, "y": 0}, {"id": 2, "x": 1, "y": 0}, {"id": 3, "x": 2, "y": 0}],
            "edges": [{"from": 1, "to": 2}, {"from": 2, "to": 3}, {"from": 3, "to": 1, "cost": 0.5}]}"#;
        let g = JsonGraph::from_json_str(text).unwrap();
        assert!(g.is_directed());
        assert_eq!((g.node_count(), g.edge_count()), (3, 3));
        assert_eq!(g.plan(1, 3, &GraphQuery::astar()).unwrap().cost, Some(2.0));
        let back = g.plan(3, 2, &GraphQuery::dijkstra()).unwrap();
        assert_eq!(back.path, vec![3, 1, 2]);
        assert_eq!(back.cost, Some(1.5));
        // The 0.5 edge over length 2 scales the heuristic down to 0.25.
        assert!((g.heuristic_scale() - 0.25).abs() < 1e-9);
        let mut p = Vec::new();
        g.predecessors(g.node_of(1).unwrap(), &mut p);
        assert_eq!(p, vec![(g.node_of(3).unwrap(), 0.5)]);
        let no = JsonGraph::from_json_str(r#"{"directed": true, "nodes": [{"id": 0}, {"id": 1}], "edges": [{"from": 0, "to": 1, "cost": 1}]}"#).unwrap();
        let r = no.plan(1, 0, &GraphQuery::astar()).unwrap();
        assert_eq!(r.status, SearchStatus::NoPath);
        assert!(r.path.is_empty() && r.cost.is_none());
        assert_eq!(no.heuristic_scale(), 0.0); // no positions
    }

    type RawCase = (Vec<(f64, f64)>, Vec<(usize, usize, Option<f64>)>, bool);

    fn random_file() -> impl Strategy<Value = RawCase> {
        (2usize..25).prop_flat_map(|n| {
            (
                prop::collection::vec((-50.0..50.0f64, -50.0..50.0f64), n),
                prop::collection::vec((0..n, 0..n, prop::option::of(0.0..80.0f64)), 0..(3 * n)),
                prop::bool::ANY,
            )
        })
    }

    fn to_json((pts, edges, directed): &RawCase) -> String {
        let nodes: Vec<String> = pts
            .iter()
            .enumerate()
            .map(|(i, (x, y))| format!(r#"{{"id": {}, "x": {x}, "y": {y}}}"#, 1000 + 3 * i))
            .collect();
        let es: Vec<String> = edges
            .iter()
            .map(|&(a, b, c)| match c {
                Some(c) => format!(
                    r#"{{"from": {}, "to": {}, "cost": {c}}}"#,
                    1000 + 3 * a,
                    1000 + 3 * b
                ),
                None => format!(r#"{{"from": {}, "to": {}}}"#, 1000 + 3 * a, 1000 + 3 * b),
            })
            .collect();
        format!(
            r#"{{"directed": {directed}, "nodes": [{}], "edges": [{}]}}"#,
            nodes.join(","),
            es.join(",")
        )
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]

        /// A* with the scaled heuristic equals Dijkstra and petgraph's Dijkstra, whatever the
        /// explicit costs (even below the Euclidean length).
        #[test]
        fn astar_equals_dijkstra_and_petgraph(case in random_file(), s in 0usize..25, t in 0usize..25) {
            let g = JsonGraph::from_json_str(&to_json(&case)).unwrap();
            let n = case.0.len();
            let (s, t) = (1000 + 3 * (s % n) as u64, 1000 + 3 * (t % n) as u64);
            let a = g.plan(s, t, &GraphQuery::astar()).unwrap();
            let d = g.plan(s, t, &GraphQuery::dijkstra()).unwrap();
            prop_assert_eq!(a.cost.is_some(), d.cost.is_some());
            let mut pg = petgraph::Graph::<(), f64>::new();
            let idx: Vec<_> = (0..n).map(|_| pg.add_node(())).collect();
            for &(x, y, c) in &case.1 {
                let c = c.unwrap_or_else(|| {
                    let (p, q) = (case.0[x], case.0[y]);
                    (p.0 - q.0).hypot(p.1 - q.1)
                });
                pg.add_edge(idx[x], idx[y], c);
                if !case.2 { pg.add_edge(idx[y], idx[x], c); }
            }
            let want = petgraph::algo::dijkstra(&pg, idx[((s - 1000) / 3) as usize], None, |e| *e.weight());
            let want = want.get(&idx[((t - 1000) / 3) as usize]).copied();
            prop_assert_eq!(want.is_some(), a.cost.is_some());
            if let (Some(ca), Some(cd), Some(w)) = (a.cost, d.cost, want) {
                prop_assert!(costs_agree(ca, cd, 1e-9) && costs_agree(ca, w, 1e-9), "{ca} {cd} {w}");
                prop_assert!(a.stats.expanded <= d.stats.expanded);
                let nodes: Vec<GraphNode> = a.path.iter().map(|&id| g.node_of(id).unwrap()).collect();
                prop_assert!(costs_agree(path_cost(&g, &nodes).unwrap(), ca, 1e-9));
                let w3 = g.plan(s, t, &GraphQuery::weighted(3.0)).unwrap();
                prop_assert!(w3.cost.unwrap() <= 3.0 * cd + 1e-9);
            }
        }
    }
}
