"""musco.Model: the model's components as DataFrames, and edits that return a new Model."""

import pytest

import musco

RAJAGOPAL18 = "models/rajagopal18/subject_walk_armless_18musc.osim"


def osim_names(path, tag):
    """The names of the <tag name="..."> elements of an .osim file outside its <defaults>, read
    here with ElementTree."""
    import xml.etree.ElementTree as ET

    root = ET.parse(path).getroot()
    defaults = {id(e) for d in root.iter("defaults") for e in d.iter()}
    return [e.get("name") for e in root.iter(tag) if id(e) not in defaults]


def test_components_match_the_file(source):
    path = source / RAJAGOPAL18
    model = musco.Model(path)
    muscles = osim_names(path, "DeGrooteFregly2016Muscle") + osim_names(
        path, "Millard2012EquilibriumMuscle") + osim_names(path, "Thelen2003Muscle")
    assert sorted(model.muscles.index) == sorted(muscles)
    assert sorted(model.coordinates.index) == sorted(osim_names(path, "Coordinate"))
    assert set(model.bodies.index) == {"ground"} | set(osim_names(path, "Body"))
    assert model.bodies.index[0] == "ground"
    assert (model.bodies.drop(index="ground")["mass"] > 0).all()
    assert (model.muscles["max_isometric_force"] > 0).all()
    assert set(model.coordinates["motion_type"]) <= {"rotational", "translational", "coupled"}
    assert model.coordinates.loc["knee_angle_r", "path"] == "/jointset/walker_knee_r/knee_angle_r"
    assert "18 muscles" in repr(model)


def test_edits_return_new_models(source):
    model = musco.Model(source / RAJAGOPAL18)
    welded = model.weld("subtalar_r", "mtp_r")
    assert "subtalar_angle_r" in model.coordinates.index
    assert "subtalar_angle_r" not in welded.coordinates.index
    assert "mtp_angle_r" not in welded.coordinates.index
    assert welded.joints.loc["subtalar_r", "type"] == "WeldJoint"

    removed = model.remove_muscles("soleus_r", "tib_ant_r")
    assert set(model.muscles.index) - set(removed.muscles.index) == {"soleus_r", "tib_ant_r"}

    reserved = welded.add_reserves(10, bound=2)
    added = reserved.actuators.drop(index=welded.actuators.index)
    assert len(added) > 0 and all(n.startswith("reserve_jointset_") for n in added.index)
    assert (added["optimal_force"] == 10).all() and (added["max_control"] == 2).all()
    assert "reserve" in reserved.notes[0]
    assert reserved.inverse_options()["weld"] == ["subtalar_r", "mtp_r"]


def test_bad_edits_raise_input_error(source):
    model = musco.Model(source / RAJAGOPAL18)
    with pytest.raises(musco.InputError, match="no_such_muscle"):
        model.remove_muscles("no_such_muscle")
    with pytest.raises(musco.InputError, match="no_such_joint"):
        model.weld("no_such_joint")
    with pytest.raises(musco.InputError) as info:
        musco.Model(source / "models" / "nope.osim")
    assert info.value.file.endswith("nope.osim")
