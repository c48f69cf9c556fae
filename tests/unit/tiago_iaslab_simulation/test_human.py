"""The human's decision logic, without ROS."""
import pytest

from tiago_iaslab_simulation.human import Human, NotReadyError


def test_all_objects_are_three_distinct_ids():
    for seed in range(1, 30):
        assert sorted(Human(seed).ids(True, True)) == [1, 2, 3]


def test_seed_reproduces_the_order():
    assert [Human(5).ids(True, True) for _ in range(3)] == [Human(5).ids(True, True) for _ in range(3)]


def test_orders_vary_with_the_seed():
    assert len({tuple(Human(s).ids(True, True)) for s in range(1, 40)}) == 6


def test_unseeded_orders_differ_between_runs():
    seqs = {tuple(tuple(h.ids(True, True)) for _ in range(20)) for h in (Human(None), Human(None))}
    assert len(seqs) == 2  # equal by chance with probability 6**-20


def test_one_object():
    h = Human(3)
    ids = [h.ids(True, False) for _ in range(50)]
    assert all(len(x) == 1 and x[0] in (1, 2, 3) for x in ids)
    assert {x[0] for x in ids} == {1, 2, 3}


def test_not_ready_is_an_error():
    with pytest.raises(NotReadyError, match="ready=false"):
        Human(1).ids(False, True)
