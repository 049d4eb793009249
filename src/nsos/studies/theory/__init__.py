"""Theory beside the simulations (docs/theory.md): the site-oriented n-cluster approximation of the
NS model at any vmax and p and of NSOS with rule 2 (``cluster_flow``), and the exact flow of the
NS model at vmax = 1."""

from .cluster import ClusterState, exact_flow_vmax1, ns_cluster_flow
from .overtaking import cluster_flow, fundamental_diagram, nsos_cluster_flow

__all__ = ["ClusterState", "cluster_flow", "exact_flow_vmax1", "fundamental_diagram", "ns_cluster_flow",
           "nsos_cluster_flow"]
