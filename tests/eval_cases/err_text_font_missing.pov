text { ttf "no_such_font.ttf" "abc" 1, 0 }
