from cabto.cli import main

main()
