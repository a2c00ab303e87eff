"""Model ids resolve offline: a typo is one line with "did you mean", without the network."""

from __future__ import annotations

import socket

import pytest

from monta.backends import BackendError, make_backend
from monta.backends.registry import backend_specs, check_backend
from monta.backends.resolve import ALLOW_DOWNLOAD_ENV, close_model_names, downloads_allowed, resolve_model_id


@pytest.fixture
def no_network(monkeypatch: pytest.MonkeyPatch) -> None:
    """Any connection attempt fails the test."""

    def refuse(*args: object, **kwargs: object) -> None:
        raise AssertionError("tried to open a network connection")

    monkeypatch.setattr(socket.socket, "connect", refuse)
    monkeypatch.delenv(ALLOW_DOWNLOAD_ENV, raising=False)


@pytest.mark.parametrize(("kind", "typo", "meant"), [("local", "smolm2-135m", "smollm2-135m"), ("embedding", "all-minilm-l6", "all-minilm-l6-v2")])
def test_misspelled_model_id_fails_fast_with_did_you_mean(no_network: None, kind: str, typo: str, meant: str) -> None:
    # how fast: python -m benchmarks resolve
    with pytest.raises(BackendError, match=rf"^monitor\.backend\.model: unknown model '{typo}' .*did you mean '{meant}'\?$"):
        make_backend({"kind": kind, "model": typo}, where="monitor.backend")


def test_uncached_hub_id_is_refused_offline_unless_allowed(no_network: None) -> None:
    with pytest.raises(BackendError, match="allow_download: true"):
        resolve_model_id("someone/not-a-cached-model-xyz")
    assert resolve_model_id("someone/not-a-cached-model-xyz", allow_download=True).local_files_only is False


def test_env_variable_opts_in_to_downloads(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv(ALLOW_DOWNLOAD_ENV, "1")
    assert downloads_allowed(None) is True


def test_spec_setting_overrides_the_environment(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv(ALLOW_DOWNLOAD_ENV, "1")
    assert downloads_allowed(False) is False


def test_typo_of_a_shipped_alias_is_refused_even_with_downloads_on(no_network: None) -> None:
    with pytest.raises(BackendError, match="did you mean 'smollm2-135m'"):
        resolve_model_id("smollm2-135", allow_download=True)


def test_close_names_are_at_most_three_closest_first() -> None:
    assert close_model_names("smollm2-13m") == ["smollm2-135m"]


def test_local_folder_is_loaded_offline(tmp_path) -> None:
    assert resolve_model_id(str(tmp_path)).local_files_only is True


def test_check_backend_resolves_without_loading(no_network: None) -> None:
    with pytest.raises(BackendError, match=r"^a\.backend\.model: unknown model 'smolm2-135m'"):
        check_backend({"kind": "local", "model": "smolm2-135m", "threads": 1}, where="a.backend")


def test_check_backend_rejects_unknown_fields() -> None:
    with pytest.raises(Exception, match=r"^b\.treads: unknown field for kind 'local'"):
        check_backend({"kind": "local", "treads": 1}, where="b")


def test_backend_specs_finds_every_nested_backend() -> None:
    params = {
        "monitor": {"kind": "embedding", "backend": {"kind": "embedding"}},
        "subtask_adapter": {"kind": "llm", "backend": "local:smollm2-135m"},
        "noise": 0.1,
    }
    found = [where for where, _ in backend_specs(params, "p")]
    assert found == ["p.monitor.backend", "p.subtask_adapter.backend"]


def test_allow_download_is_a_backend_field(no_network: None) -> None:
    check_backend({"kind": "local", "model": "someone/not-cached-xyz", "allow_download": True}, where="b")
    with pytest.raises(BackendError, match=r"^b\.model: .*allow_download: true"):
        check_backend({"kind": "embedding", "model": "someone/not-cached-xyz"}, where="b")


def test_missing_folder_is_refused_before_loading(tmp_path) -> None:
    with pytest.raises(BackendError, match=r"^model: no such folder '/.*/nope'"):
        resolve_model_id(str(tmp_path / "nope"))
