"""A designer's own aircraft: derivative sets by source at the heights a command asks for
(:mod:`.sets`, cached on disk), the designer's warnings (:mod:`.checks`) and the trim and WIG
criteria vs height (:mod:`.criteria`)."""
