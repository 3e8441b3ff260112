"""What is not learned: open-loop command generators and classical controllers."""
