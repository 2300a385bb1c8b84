from fossen_cli.cli import main

main()
