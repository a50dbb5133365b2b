# Gold for h04-shiratama.txt (webstyle11, writer h: a children's hiragana recipe; written and annotated blind from the
# spec; CC0-1.0). Parboiled rice-flour dumplings, iced, with canned fruit and soda.
id: h04-shiratama
recipe: h04-shiratama.txt
steps:
  - n: 1
    tasks:
      - [add, "U:ボウル", "F:しらたまこ|白玉粉"]
      - [add, "A:みず|水", "S:すこしずつ|少しずつ"]   # くわえながら (rule 2)
      - [knead]                       # こねる; てで: no code
    dropped: [comment]                # a texture guide
  - n: 2
    tasks:
      - [shape, "S:ころころ"]         # まるめる; ? ころころ as S (manner); わける has no row
    dropped: [comment]                # ? おす (押す) has no row: a sentence with no listed verb
  - n: 3
    tasks:
      - [boil, "A:おゆ|湯"]           # ? わかして もらう: an adult boils the water; the act is a boil all the same
  - n: 4
    tasks:
      - [add, "A:おゆ|湯", "F:しらたま", "S:そっと"]   # おゆに: a destination
      - [parboil, "S:1ぷん|1分"]      # うきあがってから: a state
  - n: 5
    tasks:
      - [transfer, "T:あみじゃくし"]  # ? すくう (scoop out) read as 取り出す (rule 15); あみじゃくし typed T
      - [add, "A:こおりみず|氷水"]    # こおりみずに いれる
      - [rest]                        # ひやす
  - n: 6
    tasks:
      - [add, "U:うつわ|器", "F:くだもの|もも|みかん", "A:シロップ"]   # ? くだもの names the canned fruit; シロップごと coded as with it (webstyle10 s03 たれごと); あける (open a can) has no row
  - n: 7
    tasks:
      - [drain, "F:しらたま"]         # みずけを きる; the food owning the water coded (webstyle10)
      - [add]
      - [pour, "F:サイダー"]          # ? そそいだら (rule 3) before できあがり; a soft drink typed F like juices
  - n: 8
    excluded: comment                 # ? about eating leftovers (〜ときは, but no cooking action to make conditional)
