"""The cleanup's configuration: settings that only one exploration reads."""

import pytest

from cliargs import ConfigError
from cliargs.settings import replaced
from tests.cleanup_cases import TINY


@pytest.mark.parametrize("given, flag", [({"experience.rex_explore": 6}, "--rex-explore"),
                                         ({"experience.rex_alpha": 1.0}, "--rex-alpha"),
                                         ({"experience.rex.zeta": 3.0}, "--rex-zeta")])
def test_rex_settings_without_rex_are_refused(given, flag):
    """Catches --rex-explore (or another of REX's settings) silently ignored when no
    exploration is rex, while the same settings with rex are taken."""
    with pytest.raises(ConfigError, match=f"^{flag}: for --exploration rex"):
        replaced(TINY, given)
    taken = replaced(TINY, {**given, "experience.exploration": ("random", "rex")})
    assert taken.experience.budget("rex") == given.get("experience.rex_explore", 12)
