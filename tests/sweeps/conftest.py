import pytest

from sweep_files import write_sweep


@pytest.fixture
def small_sweep(tmp_path):
    """Four cases (tail volume x tail height) at three heights."""
    return write_sweep(tmp_path, 'heights = [2.0, 1.0, 0.5]\n'
                                 '[parameters]\ntail_volume = [1.5, 2.5]\n'
                                 'tail.z_m = [2.5, 4.0]\n')
