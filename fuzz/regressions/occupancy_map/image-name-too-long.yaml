image: m.'pddddddddddNSt6loc{{{{{{{{!Oddddddd{{{{{{{{{{!Oddddddd{{{{{{{{{{!Oddddddd{{{{{{{{!Oddddddd){{{{{{{!ale5ddddddddddddddddddddddddddddddddddddddddddd6ddltSdocale5ddddddddddd0dddddddddddddddddddddddO{{{{{{{{{{{!Oddddddd{{{{{{{{{{!Oddddddd{{{!Odddddddddddddddddddddddddddddddddddd{{agm
resolution: 0.5
