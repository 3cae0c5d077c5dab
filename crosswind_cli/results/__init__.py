"""Results on disk: HDF5 files with provenance, written atomically; reading and showing them."""

from .hdf5 import atomic_h5, write_provenance
from .reading import read_file, read_results

__all__ = ["atomic_h5", "read_file", "read_results", "write_provenance"]
