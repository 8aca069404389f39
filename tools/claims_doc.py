"""Write docs/claims.md from the claims inventory (src/groundeffect/report/claims.py).

    python tools/claims_doc.py            # rewrite the page
    python tools/claims_doc.py --check    # exit 1 if the page is stale

tests/report/test_claims.py checks the page too.
"""

from __future__ import annotations

import sys
from pathlib import Path

from groundeffect.report.claims import markdown

PAGE = Path(__file__).resolve().parents[1] / "docs" / "claims.md"


def main(argv: list[str]) -> int:
    text = markdown()
    if "--check" in argv:
        if PAGE.read_text(encoding="utf-8") != text:
            print(f"{PAGE} is stale; run python tools/claims_doc.py", file=sys.stderr)
            return 1
        return 0
    PAGE.write_text(text, encoding="utf-8")
    print(f"wrote {PAGE}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
