"""Theory beside the simulations (docs/theory.md): the site-oriented n-cluster approximation of the
NS model at any vmax and p (``cluster_flow``), and the exact flow of its vmax = 1 case."""

from .cluster import ClusterState, cluster_flow, exact_flow_vmax1, fundamental_diagram

__all__ = ["ClusterState", "cluster_flow", "exact_flow_vmax1", "fundamental_diagram"]
