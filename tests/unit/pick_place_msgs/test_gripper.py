"""The shared finger-gap measure and holding threshold (pick_place_msgs.gripper), as Node A and Node C use them."""
import pytest

from pick_place_msgs.gripper import FINGER_JOINTS, MIN_HOLDING_GAP, finger_gap, is_holding


def test_the_gap_is_the_sum_of_both_finger_joints():
    names = ["arm_1_joint"] + list(FINGER_JOINTS)
    assert finger_gap(names, [1.0, 0.024, 0.026]) == pytest.approx(0.05)


def test_a_missing_finger_joint_is_a_clear_error():
    with pytest.raises(ValueError, match="gripper_right_finger_joint"):
        finger_gap(["gripper_left_finger_joint"], [0.02])


@pytest.mark.parametrize("width", [0.05, 0.052, 0.07])      # cube, hexagon across flats, triangle
def test_closed_on_any_object_is_holding(width):
    assert is_holding(width - 0.002)


@pytest.mark.parametrize("gap", [0.0, 0.0005, 0.009])
def test_closed_on_nothing_is_not_holding(gap):
    assert not is_holding(gap)


def test_the_threshold_lies_between_empty_and_the_narrowest_object():
    assert 0.005 < MIN_HOLDING_GAP < 0.05 - 0.006      # the narrowest object less Node C's allowed settling
