# Gold for b17-ingen-gomaae.txt (written for this project, CC0-1.0). One step a line.
id: b17-ingen-gomaae
recipe: b17-ingen-gomaae.txt
steps:
  - n: 1
    tasks:
      - [wash, "F:いんげん|さやいんげん", "S:綺麗に"]
      - [cut]  # 切り落とす: first verb (rule 4); ヘタ not coded
      - [cut]
  - n: 2
    tasks:
      - [boil, "E:鍋", "A:湯"]
      - [add, "A:塩"]
      - [parboil, "F:いんげん|さやいんげん", "S:2分"]
      - [drain, "U:ザル"]
      - [transfer, "A:冷水"]  # 冷水にとる: 取る into something
      - [rest]  # 冷めたら after a transfer: a task (rule 14, no subject written)
      - [wipe, "T:キッチンペーパー", "S:しっかり"]
    dropped: [comment]  # 〜のがコツです
  - n: 3
    tasks:
      - [add, "U:ボウル", "F:白すりごま", "A:砂糖", "A:しょうゆ"]  # ごま衣 group expands; sesame is F
      - [mix]
      - [add, "F:いんげん|さやいんげん"]
      - [mix]  # 和える
    dropped: [comment, comment]  # two tips; the second (〜ても…よくなります) is a serving variation
